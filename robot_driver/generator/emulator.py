"""scpi_emulator: a RIGOL DG1000Z-like waveform generator answering raw SCPI on a loopback TCP port.

It keeps the state of both channels, answers the subset driver_node uses (and the queries a test or an operator
needs to watch the outputs: :OUTPn?, :SOURn:APPL?, :OUTPn:IMP?), and fills its error queue on bad commands, as
the instrument does (docs/hardware.md lists the facts of the DG1000Z Programming Guide it follows). Every
connection sees the same instrument, so a second client can watch (or change) what the driver does. The first
stdout line is the pyserial URL socket://127.0.0.1:PORT, the second the VISA resource string
TCPIP0::127.0.0.1::PORT::SOCKET; either works as driver_node's `port`. --output-log PATH records every change of
either channel with its time.monotonic() stamp and the client that made it (robot_driver.generator.output_log),
so a test can check the invariants at the instrument.
"""
import argparse
import math
import signal
import socket
import socketserver
import sys
import threading
import time
from collections import deque
from dataclasses import dataclass
from typing import Optional

from robot_driver.generator import scpi
from robot_driver.generator.output_log import OutputLogWriter

ERROR_QUEUE_SIZE = 20
UNDEFINED_HEADER = (-113, 'Undefined header')
ILLEGAL_PARAMETER = (-224, 'Illegal parameter value')
OUT_OF_RANGE = (-222, 'Data out of range')
MISSING_PARAMETER = (-109, 'Missing parameter')
QUEUE_OVERFLOW = (-350, 'Queue overflow')
LONG_FORMS = {'SOURCE': 'SOUR', 'APPLY': 'APPL', 'OUTPUT': 'OUTP', 'SYSTEM': 'SYST', 'ERROR': 'ERR',
              'SQUARE': 'SQU', 'SINUSOID': 'SIN', 'IMPEDANCE': 'IMP'}
FUNCTIONS = {'SQU', 'SIN', 'DC'}


SOURCE_IMPEDANCE_OHM = 50.0
HIGH_Z_REPLY = '9.900000E+37'  # what :OUTPn:IMP? answers for INFinity (Programming Guide 2-56)
MIN_LOAD_OHM, MAX_LOAD_OHM = 1.0, 10000.0


@dataclass
class Channel:
    function: str = 'SIN'
    frequency_hz: float = 1000.0
    amplitude_vpp: float = 5.0
    offset_v: float = 0.0
    phase_deg: float = 0.0
    output: bool = False
    load_ohm: float = 50.0  # the load the instrument assumes: 50 ohm after *RST; math.inf: high impedance (INF)

    def limits(self):
        """(max Vpp, max |offset| + Vpp/2) as set for the present load: what the 50 ohm source puts across it."""
        scale = 1.0 if math.isinf(self.load_ohm) else self.load_ohm / (self.load_ohm + SOURCE_IMPEDANCE_OHM)
        return scpi.MAX_VPP_HIGH_Z * scale, scpi.MAX_ABS_V_HIGH_Z * scale


class Instrument:
    """The generator's state machine: execute() one command line, get the reply line or None."""

    def __init__(self, model='DG1062Z', serial_number='DG1ZA000000001', firmware='00.01.14', clamp=False):
        self.model, self.serial_number, self.firmware = model, serial_number, firmware
        self.channels = {1: Channel(), 2: Channel()}
        self.errors = deque()
        self.clamp = clamp  # out-of-range settings clamped to the limit without an error, as seen on some firmware
        self.lock = threading.Lock()
        self.output_log = OutputLogWriter(None)

    def execute(self, line: str, client: int = 0) -> Optional[str]:
        """The reply to one command line from client (its TCP port, for the output log)."""
        with self.lock:
            try:
                return self._execute_line(line)
            finally:
                self.output_log.record(self.channels, time.monotonic(), client)

    def _execute_line(self, line: str) -> Optional[str]:
        header, _, argument = line.strip().partition(' ')
        if not header:
            return None
        try:
            return self._execute(header.upper().lstrip(':'), argument.strip())
        except (ValueError, IndexError):
            self._error(ILLEGAL_PARAMETER)
            return None

    def _execute(self, header: str, argument: str) -> Optional[str]:
        if header == '*IDN?':
            return f'Rigol Technologies,{self.model},{self.serial_number},{self.firmware}'
        if header == '*RST':
            self.channels = {1: Channel(), 2: Channel()}
            return None
        if header == '*CLS':
            self.errors.clear()
            return None
        if header == '*OPC?':
            return '1'
        parts = [_short(part) for part in header.split(':')]
        if parts == ['SYST', 'ERR?']:
            code, message = self.errors.popleft() if self.errors else (0, 'No error')
            return f'{code},"{message}"'
        node, number, query = _split_node(parts[0])
        channel = self.channels.get(number)
        if channel is None or node not in ('SOUR', 'OUTP') or (query and len(parts) > 1):
            return self._error(UNDEFINED_HEADER)
        rest = parts[1:]
        if node == 'OUTP' and not rest:
            if query:
                return 'ON' if channel.output else 'OFF'
            channel.output = _on_off(argument)
        elif node == 'OUTP' and rest in (['IMP'], ['LOAD']):
            channel.load_ohm = _load(argument)
        elif node == 'OUTP' and rest in (['IMP?'], ['LOAD?']):
            return HIGH_Z_REPLY if math.isinf(channel.load_ohm) else f'{channel.load_ohm:.6E}'
        elif node == 'SOUR' and rest == ['APPL?']:
            return (f'"{channel.function},{channel.frequency_hz:.6E},{channel.amplitude_vpp:.6E},'
                    f'{channel.offset_v:.6E},{channel.phase_deg:.6E}"')
        elif node == 'SOUR' and len(rest) == 2 and rest[0] == 'APPL' and _short(rest[1]) in FUNCTIONS:
            self._apply(channel, _short(rest[1]), argument)
        else:
            return self._error(UNDEFINED_HEADER)
        return None

    def _apply(self, channel: Channel, function: str, argument: str) -> None:
        values = [value.strip().upper() for value in argument.split(',')] if argument else []
        if len(values) > 4:
            self._error(ILLEGAL_PARAMETER)
            return
        current = [channel.frequency_hz, channel.amplitude_vpp, channel.offset_v, channel.phase_deg]
        numbers = [current[i] if i >= len(values) or values[i] == 'DEF' else float(values[i]) for i in range(4)]
        frequency, amplitude, offset, phase = numbers
        max_vpp, max_abs = channel.limits()
        swing = 0.0 if function == 'DC' else amplitude / 2.0
        if not (scpi.MIN_FREQUENCY_HZ <= frequency <= scpi.MAX_SQUARE_HZ and 0.0 <= amplitude <= max_vpp
                and abs(offset) + swing <= max_abs and -360.0 <= phase <= 360.0):
            if not self.clamp:
                self._error(OUT_OF_RANGE)
                return
            frequency = min(max(frequency, scpi.MIN_FREQUENCY_HZ), scpi.MAX_SQUARE_HZ)
            amplitude = min(max(amplitude, 0.0), max_vpp)
            swing = 0.0 if function == 'DC' else amplitude / 2.0
            offset = math.copysign(min(abs(offset), max_abs - swing), offset)
            numbers = [frequency, amplitude, offset, min(max(phase, -360.0), 360.0)]
        channel.function = function
        channel.frequency_hz, channel.amplitude_vpp, channel.offset_v, channel.phase_deg = numbers

    def _error(self, error) -> None:
        if len(self.errors) >= ERROR_QUEUE_SIZE - 1:
            if self.errors[-1] != QUEUE_OVERFLOW:
                self.errors.append(QUEUE_OVERFLOW)
            return None
        self.errors.append(error)
        return None


def _short(mnemonic: str) -> str:
    for long_form, short_form in LONG_FORMS.items():
        if mnemonic.startswith(long_form):
            return short_form + mnemonic[len(long_form):]
    return mnemonic


def _split_node(mnemonic: str):
    """('OUTP', 2, True) from 'OUTP2?'; no number means channel 1."""
    query = mnemonic.endswith('?')
    mnemonic = mnemonic.rstrip('?')
    stem = mnemonic.rstrip('0123456789')
    digits = mnemonic[len(stem):]
    return stem, int(digits) if digits else 1, query


def _on_off(argument: str) -> bool:
    value = argument.upper()
    if value in ('ON', '1'):
        return True
    if value in ('OFF', '0'):
        return False
    raise ValueError(argument)


def _load(argument: str) -> float:
    """The load in ohms (math.inf for INFinity, MINimum 1, MAXimum 10 k); ValueError outside 1 ohm to 10 kohm."""
    value = argument.upper()
    if value.startswith('INF'):
        return math.inf
    if value.startswith('MIN'):
        return MIN_LOAD_OHM
    if value.startswith('MAX'):
        return MAX_LOAD_OHM
    ohms = float(value)
    if not MIN_LOAD_OHM <= ohms <= MAX_LOAD_OHM:
        raise ValueError(argument)
    return ohms


def serve(instrument: Instrument, port: int) -> socketserver.ThreadingTCPServer:
    """A server (not started yet) giving every connection the same instrument."""
    class Connection(socketserver.StreamRequestHandler):
        def setup(self):
            super().setup()
            self.connection.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)  # answer each query at once

        def handle(self):
            for raw in self.rfile:
                reply = instrument.execute(raw.decode('ascii', 'replace'), self.client_address[1])
                if reply is not None:
                    self.wfile.write((reply + '\n').encode('ascii'))

    class Server(socketserver.ThreadingTCPServer):
        allow_reuse_address = True  # a restarted emulator takes its port back at once
        daemon_threads = True

    return Server(('127.0.0.1', port), Connection)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog='scpi_emulator', description=__doc__.split('\n')[0])
    parser.add_argument('--port', type=int, default=5555,
                        help='TCP port on 127.0.0.1, 5555 as on the DG1000Z (0: pick a free one)')
    parser.add_argument('--model', default='DG1062Z', help='model named in the *IDN? reply')
    parser.add_argument('--serial', help='serial number in the *IDN? reply (default: DG1ZA + the port, so two '
                        'emulators are two instruments and a restarted one is the same)')
    parser.add_argument('--clamp', action='store_true',
                        help='clamp out-of-range settings to the limit without an error (as some firmware does)')
    parser.add_argument('--output-log', metavar='PATH', help='CSV of every change of the outputs, with the client')
    args = parser.parse_args(argv)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    instrument = Instrument(model=args.model, clamp=args.clamp)
    instrument.output_log = OutputLogWriter(args.output_log)
    instrument.output_log.record(instrument.channels, time.monotonic(), 0)
    server = serve(instrument, args.port)
    port = server.server_address[1]
    instrument.serial_number = args.serial or f'DG1ZA{port:09d}'
    print(f'socket://127.0.0.1:{port}', flush=True)
    print(f'TCPIP0::127.0.0.1::{port}::SOCKET', flush=True)
    try:
        server.serve_forever(poll_interval=0.05)
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
        instrument.output_log.close()
    return 0


if __name__ == '__main__':
    sys.exit(main())
