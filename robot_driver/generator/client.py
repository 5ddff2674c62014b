"""The waveform generator over SCPI through pyvisa (pyvisa-py), held by a guard process that switches the outputs
off when this process dies (robot_driver.generator.guard).

`port` is a VISA resource string or a pyserial URL/device (robot_driver.generator.resource). On connect: *IDN?
must name a known model, then the outputs go off and into high impedance (an instrument found with its outputs
on is switched off and reported). apply() sends only what changed, one command per message; the error queue
(:SYST:ERR?) is read after every change, and the settings are read back before an output is switched on.
Then, on every call (every heartbeat period), the outputs, settings and impedances are read back and
compared with the drive: the drive apply() returns is what the instrument reports, and a difference (the
front panel, another controller, a reset) is a DeviceMismatch. An error in the queue, or settings the
instrument did not take as sent (it may clamp a value instead of refusing it), switch the outputs off
(DeviceRefused).
"""
import json
import os
import select
import signal
import subprocess
import sys
import time
import weakref
from typing import List, Optional

from robot_driver.generator import scpi
from robot_driver.generator.resource import visa_resource
from robot_driver.hv.devices import (Device, DeviceError, DeviceHeld, DeviceInfo, DeviceMismatch, DeviceReadings,
                                     DeviceRefused)
from robot_driver.hv.safety_gate import OFF, Drive

MAX_QUEUED_ERRORS = 20  # more than a DG1000Z keeps
GUARD_ANSWER_MARGIN_S = 2.0  # beyond the instrument's own timeouts, before the guard counts as hung


class GuardProcess:
    """The guard of one client: started at the first connect, kept across reconnects (starting Python and
    pyvisa takes most of a second), ended when the client goes away or this process exits."""

    def __init__(self):
        self.process: Optional[subprocess.Popen] = None
        self._pending = b''

    def request(self, payload: dict, timeout_s: float):
        """The guard's answer to payload; DeviceError when it reports an error, dies or hangs."""
        if self.process is None or self.process.poll() is not None:
            self._start()
        try:
            self.process.stdin.write((json.dumps(payload) + '\n').encode())
            self.process.stdin.flush()
            answer = json.loads(self._read_line(time.monotonic() + timeout_s))
        except (OSError, ValueError) as error:
            self.stop()
            raise DeviceError(f'generator guard: {error}') from error
        if 'error' in answer:
            raise (DeviceHeld if answer.get('held') else DeviceError)(answer['error'])
        return answer['ok']

    def _start(self) -> None:
        self._pending = b''
        self.process = subprocess.Popen([sys.executable, '-m', 'robot_driver.generator.guard'],
                                        stdin=subprocess.PIPE, stdout=subprocess.PIPE, start_new_session=True)

    def _read_line(self, deadline: float) -> bytes:
        out = self.process.stdout.fileno()
        while b'\n' not in self._pending:
            ready, _, _ = select.select([out], [], [], max(0.0, deadline - time.monotonic()))
            if not ready:
                raise OSError('no answer in time: the guard hangs')
            data = os.read(out, 65536)
            if not data:
                raise OSError(f'the guard died (exit code {self.process.wait()})')
            self._pending += data
        line, self._pending = self._pending.split(b'\n', 1)
        return line

    def stop(self) -> None:
        """End the guard: its pipe closed, it switches off what it holds and exits."""
        process, self.process = self.process, None
        if process is None:
            return
        try:
            process.stdin.close()
            process.wait(3.0)
        except (OSError, subprocess.TimeoutExpired):
            process.send_signal(signal.SIGTERM)  # it switches off on SIGTERM too
            try:
                process.wait(2.0)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
        process.stdout.close()


class GeneratorClient(Device):
    def __init__(self, port: str, amplifier_gain=100.0, reply_timeout_s=0.2, guard_timeout_s=0.5):
        self.port = port
        self.amplifier_gain = amplifier_gain
        self.reply_timeout_s = reply_timeout_s
        self.guard_timeout_s = guard_timeout_s
        self.resource = ''
        self._guard = GuardProcess()
        weakref.finalize(self, self._guard.stop)
        self._connected = False
        self._sent: List[str] = []
        self._readings = DeviceReadings()
        self._reported = ''

    def connect(self) -> DeviceInfo:
        self.close()
        try:
            self.resource = visa_resource(self.port)
        except ValueError as error:
            raise DeviceError(str(error)) from None
        reply = self._guard.request({'op': 'open', 'resource': self.resource,
                                     'timeout_ms': max(1, round(1000 * self.reply_timeout_s)),
                                     'owner': f'pid {os.getpid()} ({os.path.basename(sys.argv[0])})'},
                                    self.reply_timeout_s + GUARD_ANSWER_MARGIN_S + 5.0)  # + starting the guard
        self._connected = True
        try:
            identity = scpi.parse_identity(reply)
        except ValueError as error:
            raise DeviceError(str(error)) from error
        problem = scpi.identity_problem(identity)
        if problem:
            raise DeviceError(problem)  # close() lets go without sending it anything: it is not ours to drive
        self._request({'op': 'arm', 'off': scpi.off_commands(), 'heartbeat_timeout_s': self.guard_timeout_s})
        found = self._read_back(check_errors=False)  # errors from before are not ours: *CLS clears them
        if any(reading.output for reading in found.values()):
            self._readings.warnings.append(
                f'the generator\'s outputs were on when the driver connected ({scpi.describe_readings(found)}): '
                f'another controller, the front panel, or a driver that died without its guard; switched off')
        self._run_checked(scpi.setup_commands())
        problems = scpi.readback_problems(OFF, self.amplifier_gain, self._read_back())
        if problems:
            raise DeviceError('after setting up, the generator reports: ' + '; '.join(problems))
        self._sent = scpi.off_commands()
        return DeviceInfo(
            description=f'{scpi.MANUFACTURER} {identity.model} serial {identity.serial} fw {identity.firmware} '
                        f'through {self.resource}',
            limits=scpi.device_limits(self.amplifier_gain),
            details={'model': identity.model, 'serial': identity.serial, 'firmware': identity.firmware,
                     'resource': self.resource, 'amplifier_gain': str(self.amplifier_gain)})

    def apply(self, drive: Drive) -> Drive:
        try:
            commands = scpi.drive_commands(drive, self.amplifier_gain)
        except ValueError as error:
            self._switch_off()
            raise DeviceRefused(str(error)) from error
        expected = drive if drive.enable else OFF
        changed = [command for command in commands if command not in self._sent]
        if changed:
            self._sent = []  # unknown until the instrument says the commands took
        switching_on = [command for command in changed if command in scpi.on_commands()]
        settings = [command for command in changed if command not in switching_on]
        if settings:
            self._run_checked(settings)
        if switching_on:
            # The instrument runs each line on its own: an :OUTP ON after a refused (or clamped) :APPL would put
            # out whatever the channel then holds. So the settings must read back as sent before an output goes on.
            readings = self._read_back(check_errors=False)
            self._refuse_unless_taken(expected, readings)
            self._refuse_if_switched_on_behind(switching_on, readings)
            self._run_checked(switching_on)
        self._sent = commands
        readings = self._read_back(check_errors=not changed)
        if settings and not switching_on:
            self._refuse_unless_taken(expected, readings)
        problems = scpi.readback_problems(expected, self.amplifier_gain, readings)
        if problems:
            raise DeviceMismatch('the generator reports other outputs than applied: ' + '; '.join(problems)
                                 + ' (the front panel, another controller, or a reset)')
        reported = scpi.describe_readings(readings)
        if reported != self._reported:
            self._reported = reported
            self._readings.status['generator_outputs'] = reported
        return scpi.reported_drive(readings, self.amplifier_gain)

    def poll(self) -> DeviceReadings:
        readings, self._readings = self._readings, DeviceReadings()
        return readings

    def off(self) -> None:
        """Both outputs off, sent whatever the last known state (someone may have pressed the front panel)."""
        self._switch_off()

    def close(self) -> None:
        """Let go of the instrument (the guard switches the outputs off first once armed); the guard stays."""
        self._sent = []
        self._reported = ''
        if self._connected:
            self._connected = False
            try:
                self._guard.request({'op': 'close'}, GUARD_ANSWER_MARGIN_S + 3 * self.reply_timeout_s)
            except DeviceError:
                pass  # the guard is gone: it took the instrument with it

    def _refuse_unless_taken(self, expected: Drive, readings) -> None:
        """Outputs off unless the instrument holds the settings just sent (else DeviceRefused) and nothing else
        changed behind the driver's back, such as the output impedance (else DeviceMismatch)."""
        outside = scpi.readback_problems(expected, self.amplifier_gain, readings, fields=('high_z',))
        refused = scpi.readback_problems(expected, self.amplifier_gain, readings, fields=scpi.SETTINGS)
        if outside or refused:
            self._switch_off()
        if outside:
            raise DeviceMismatch('the generator was changed behind the driver\'s back: ' + '; '.join(outside))
        if refused:
            raise DeviceRefused('the generator did not take the settings as sent: ' + '; '.join(refused))

    def _refuse_if_switched_on_behind(self, switching_on, readings) -> None:
        """Outputs off (DeviceMismatch) if a channel this driver is about to switch on is on already: someone
        else switched it on (its ON would otherwise absorb the outside change unnoticed)."""
        already = [f'CH{channel} output ON' for channel in scpi.CHANNELS
                   if scpi.on_command(channel) in switching_on and readings[channel].output]
        if already:
            self._switch_off()
            raise DeviceMismatch('the generator was switched on behind the driver\'s back: ' + '; '.join(already)
                                 + ', applied output OFF')

    def _switch_off(self) -> None:
        # *OPC? answers once the lines before it have run: when this returns, the outputs are off.
        self._io([*scpi.off_commands(), '*OPC?'])
        self._sent = scpi.off_commands()

    def _read_back(self, check_errors=True):
        """What the instrument reports on both channels; with check_errors the error queue is read too."""
        queries = scpi.readback_queries()
        replies = self._io(queries + ([':SYST:ERR?'] if check_errors else []))
        if check_errors:
            self._raise_on_errors(replies[len(queries)])
        try:
            return scpi.parse_readback(replies[:len(queries)])
        except ValueError as error:
            raise DeviceError(f'{self.resource}: {error}') from error

    def _run_checked(self, commands: List[str]) -> None:
        """Send commands, then drain the error queue; DeviceRefused (outputs off) if it held errors."""
        self._raise_on_errors(self._io([*commands, ':SYST:ERR?'])[-1])

    def _raise_on_errors(self, first_reply: str) -> None:
        errors, reply = [], first_reply
        for _ in range(MAX_QUEUED_ERRORS):
            try:
                code, message = scpi.parse_error(reply)
            except ValueError as error:
                raise DeviceError(f'{self.resource}: {error}') from error
            if code == 0:
                break
            errors.append(f'{code} {message}')
            reply = self._io([':SYST:ERR?'])[0]
        if errors:
            self._switch_off()
            raise DeviceRefused('generator errors: ' + '; '.join(errors))

    def _io(self, lines: List[str]) -> List[str]:
        if not self._connected:
            raise DeviceError('not connected')
        return self._request({'op': 'io', 'lines': lines})

    def _request(self, payload: dict):
        lines = len(payload.get('lines', ())) + 2
        return self._guard.request(payload, lines * self.reply_timeout_s + GUARD_ANSWER_MARGIN_S)
