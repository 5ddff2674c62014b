"""board_emulator: the untethered board's firmware as a program, on a pty or on a loopback TCP port.

The first stdout line is the pyserial URL to open: the pty's device path (/dev/pts/N), or
socket://127.0.0.1:PORT with --tcp PORT (0 picks a free port). --link PATH keeps a symlink to the current
pty, so a host can reopen the same path after the emulator (or its --disconnect-after switch) made a new one.
Fault switches mimic a bad cable or a hung board: --drop-bytes, --garbage, --stall-after, --disconnect-after,
--mute-after (the board's transmit line broken: it hears and acts, nothing it sends arrives).
On TCP several hosts may connect at once (each gets the answers to its own requests; the board's session rule
decides who drives). --output-log PATH records every change of the output the board applies, with its
time.monotonic() stamp, so a test can check the invariants at the electrodes (docs/board_protocol.md).
"""
import argparse
import os
import random
import select
import signal
import socket
import sys
import time
import tty

from robot_driver.board import protocol as bp
from robot_driver.board.firmware import Battery, BoardFirmware, FirmwareLimits
from robot_driver.board.output_log import OutputLogWriter

LOOP_PERIOD_S = 0.002  # longest wait for input: bounds the board's answer latency and its ADC jitter


class PtyLink:
    """A pseudo-terminal whose slave end the host opens like a USB serial port."""

    def __init__(self, link_path=None):
        self.link_path = link_path
        self.master = self.slave = None

    def open(self) -> str:
        self.master, self.slave = os.openpty()
        tty.setraw(self.slave)  # no echo, no line editing: bytes pass as they are
        name = os.ttyname(self.slave)
        if self.link_path:
            temporary = f'{self.link_path}.{os.getpid()}'
            os.symlink(name, temporary)
            os.replace(temporary, self.link_path)
        return name

    def readable(self):
        return [self.master]

    def read(self, ready):
        """[(peer, bytes)] received; on a pty every host shares one line, so there is one peer."""
        return [('pty', os.read(self.master, 4096))] if self.master in ready else []

    def peers(self):
        return ['pty']

    def write(self, peer, data: bytes) -> None:
        os.write(self.master, data)

    def close(self) -> None:
        for fd in (self.master, self.slave):
            if fd is not None:
                os.close(fd)
        self.master = self.slave = None
        if self.link_path and os.path.islink(self.link_path):
            os.unlink(self.link_path)


class TcpLink:
    """A listening socket on 127.0.0.1 serving any number of host connections (raw bytes, as a serial line)."""

    def __init__(self, port: int):
        self.port = port
        self.server = None
        self.clients = []

    def open(self) -> str:
        self.server = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self.server.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self.server.bind(('127.0.0.1', self.port))
        self.server.listen(4)
        self.port = self.server.getsockname()[1]
        return f'socket://127.0.0.1:{self.port}'

    def readable(self):
        return [self.server, *self.clients]

    def read(self, ready):
        received = []
        if self.server in ready:
            client, _ = self.server.accept()
            client.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            self.clients.append(client)
        for client in [client for client in self.clients if client in ready]:
            try:
                data = client.recv(4096)
            except OSError:
                data = b''
            if data:
                received.append((client, data))
            else:  # the host closed
                self._drop(client)
        return received

    def peers(self):
        return list(self.clients)

    def write(self, peer, data: bytes) -> None:
        if peer in self.clients:
            try:
                peer.sendall(data)
            except OSError:
                self._drop(peer)

    def _drop(self, client):
        client.close()
        self.clients.remove(client)

    def close(self) -> None:
        for client in list(self.clients):
            self._drop(client)
        if self.server is not None:
            self.server.close()
            self.server = None


class FaultInjector:
    """Damages what the board sends, and decides when it stalls or drops off the line."""

    def __init__(self, args, started: float):
        self.drop_bytes = args.drop_bytes
        self.garbage = args.garbage
        self.random = random.Random(args.seed)
        self.stall = _window(started, args.stall_after, args.stall_for)
        self.disconnect = _window(started, args.disconnect_after, args.disconnect_for)
        self.mute = _window(started, args.mute_after, args.mute_for)

    def damage(self, frame: bytes, now: float) -> bytes:
        if self.active(self.mute, now):
            return b''
        if self.garbage and self.random.random() < self.garbage:
            frame = self.random.randbytes(self.random.randint(1, 24)) + frame
        if self.drop_bytes:
            frame = bytes(b for b in frame if self.random.random() >= self.drop_bytes)
        return frame

    @staticmethod
    def active(window, now: float) -> bool:
        return window is not None and window[0] <= now < window[1]


def _window(started, after, duration):
    return None if after is None else (started + after, started + after + duration)


def parse_args(argv):
    parser = argparse.ArgumentParser(prog='board_emulator', description=__doc__.split('\n')[0])
    parser.add_argument('--tcp', type=int, metavar='PORT', help='listen on 127.0.0.1:PORT instead of a pty')
    parser.add_argument('--link', metavar='PATH', help='keep a symlink PATH to the current pty')
    parser.add_argument('--board-id', default='FP-EMU-0001')
    parser.add_argument('--max-vpp', type=float, default=500.0)
    parser.add_argument('--min-frequency', type=float, default=100.0)
    parser.add_argument('--max-frequency', type=float, default=450.0)
    parser.add_argument('--max-pad', type=float, default=125.0, help='largest |footpad voltage| [V]')
    parser.add_argument('--heartbeat-timeout', type=float, default=0.5, help='HV off after this host silence [s]')
    parser.add_argument('--amplitude-slew', type=float, default=2500.0, help='fastest AC amplitude change [Vpp/s]')
    parser.add_argument('--pad-slew', type=float, default=1250.0, help='fastest change of each pad voltage [V/s]')
    parser.add_argument('--battery-mah', type=float, default=40.0)
    parser.add_argument('--time-scale', type=float, default=1.0, help='battery drains this many times faster')
    parser.add_argument('--adc-voltage', type=float, default=1.0, help='gas sensor divider voltage on ADC 0 [V]')
    parser.add_argument('--drop-bytes', type=float, default=0.0, help='probability to lose each byte sent')
    parser.add_argument('--garbage', type=float, default=0.0, help='probability to send junk before a frame')
    parser.add_argument('--stall-after', type=float, help='stop answering after this many seconds')
    parser.add_argument('--stall-for', type=float, default=1.0)
    parser.add_argument('--disconnect-after', type=float, help='drop off the line after this many seconds')
    parser.add_argument('--disconnect-for', type=float, default=1.0)
    parser.add_argument('--mute-after', type=float, help='after this many seconds, send nothing (still hear)')
    parser.add_argument('--mute-for', type=float, default=1.0)
    parser.add_argument('--seed', type=int, default=0, help='random seed of the fault injection')
    parser.add_argument('--output-log', metavar='PATH', help='CSV of every change of the applied output')
    return parser.parse_args(argv)


def log(text: str) -> None:
    print(f'[board_emulator] {text}', file=sys.stderr, flush=True)


def main(argv=None) -> int:
    args = parse_args(argv)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    now = time.monotonic()
    limits = FirmwareLimits(max_vpp=args.max_vpp, min_frequency_hz=args.min_frequency,
                            max_frequency_hz=args.max_frequency, max_pad_v=args.max_pad,
                            heartbeat_timeout_s=args.heartbeat_timeout, amplitude_slew_vpp_per_s=args.amplitude_slew,
                            pad_slew_v_per_s=args.pad_slew)
    firmware = BoardFirmware(board_id=args.board_id, limits=limits,
                             battery=Battery(args.battery_mah, args.time_scale), adc_voltage=args.adc_voltage, now=now)
    faults = FaultInjector(args, now)
    output_log = OutputLogWriter(args.output_log)
    output_log.record(firmware, now)
    link = TcpLink(args.tcp) if args.tcp is not None else PtyLink(args.link)
    print(link.open(), flush=True)
    decoders = {}  # one per peer: each host's bytes are framed on their own
    connected = True
    was_enabled = False
    try:
        while True:
            ready, _, _ = select.select(link.readable() if connected else [], [], [], LOOP_PERIOD_S)
            now = time.monotonic()
            if connected and faults.active(faults.disconnect, now):
                log('fault: disconnecting')
                link.close()
                decoders.clear()
                connected = False
            elif not connected and not faults.active(faults.disconnect, now):
                print(link.open(), flush=True)
                log('fault over: back on the line')
                connected = True
            if connected:
                stalled = faults.active(faults.stall, now)
                for peer, data in link.read(ready):
                    if stalled:
                        continue  # a hung board hears nothing
                    for frame in decoders.setdefault(peer, bp.FrameDecoder()).feed(data):
                        reply = firmware.handle(frame, now)
                        output_log.record(firmware, now)
                        if reply is not None:
                            link.write(peer, faults.damage(reply, now))
                for gone in set(decoders) - set(link.peers()):
                    del decoders[gone]
                samples = firmware.tick(now)
                if not stalled:
                    for peer in link.peers():
                        for sample in samples:
                            link.write(peer, faults.damage(sample, now))
            else:
                firmware.tick(now)
            output_log.record(firmware, now)
            if bool(firmware.output.enable) != was_enabled:
                was_enabled = bool(firmware.output.enable)
                log(f'HV {"on" if was_enabled else "off"}: faults {bp.fault_text(firmware.faults)}, '
                    f'battery {firmware.battery.voltage:.3f} V')
    except KeyboardInterrupt:
        pass
    finally:
        if connected:
            link.close()
        output_log.close()
    return 0


if __name__ == '__main__':
    sys.exit(main())
