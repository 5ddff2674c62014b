"""Running the device emulators from driver tests: the installed executables, as a user starts them."""
import signal
import subprocess

import pytest

from conftest import executable_path


class Emulator:
    """board_emulator or scpi_emulator in a process of its own; `url` is its first stdout line."""

    def __init__(self, name, *args, log_path=None):
        self.log = open(log_path or '/dev/null', 'ab')
        self.process = subprocess.Popen([str(executable_path(name)), *map(str, args)], stdout=subprocess.PIPE,
                                        stderr=self.log, text=True, start_new_session=True)
        self.url = self.process.stdout.readline().strip()
        assert self.url, f'{name} {args} printed no device URL (exit code {self.process.poll()})'

    def kill(self):
        """Pull the plug: SIGKILL, no goodbye on the line."""
        self.stop(signal.SIGKILL)

    def stop(self, sig=signal.SIGTERM):
        if self.process.poll() is None:
            self.process.send_signal(sig)
        code = self.process.wait(5)
        self.process.stdout.close()
        self.log.close()
        return code

    def log_text(self):
        if not self.log.closed:
            self.log.flush()
        with open(self.log.name, errors='replace') as handle:
            return handle.read()


@pytest.fixture
def emulators(tmp_path):
    """emulators(name, *args) -> Emulator; all still running at teardown are stopped."""
    started = []

    def start(name, *args):
        emulator = Emulator(name, *args, log_path=tmp_path / f'{name}-{len(started)}.log')
        started.append(emulator)
        return emulator

    yield start
    for emulator in started:
        if emulator.process.poll() is None:
            emulator.stop()


def free_tcp_port():
    import socket

    with socket.socket() as probe:
        probe.bind(('127.0.0.1', 0))
        return probe.getsockname()[1]


class Watcher:
    """A second client of the emulated instrument, through pyvisa-py as an operator's script would be."""

    def __init__(self, resource):
        import pyvisa

        self.session = pyvisa.ResourceManager('@py').open_resource(resource, read_termination='\n',
                                                                   write_termination='\n', timeout=1000)

    def outputs(self):
        return self.session.query(':OUTP1?'), self.session.query(':OUTP2?')

    def send(self, command):
        self.session.write(command)
        self.session.query('*OPC?')

    def readings(self):
        """Both channels as the instrument reports them ({1: scpi.ChannelReading, 2: ...})."""
        from robot_driver.generator import scpi

        return scpi.parse_readback([self.session.query(query) for query in scpi.readback_queries()])

    @property
    def local_port(self):
        """This client's TCP port: scpi_emulator's output log names the changes it makes by it."""
        return self.session.visalib.sessions[self.session.session].interface.getsockname()[1]

    def close(self):
        self.session.close()


def visa_of(emulator):
    return 'TCPIP0::127.0.0.1::{}::SOCKET'.format(emulator.url.rsplit(':', 1)[1])
