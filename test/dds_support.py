"""DDS test helpers: the sockets a process holds, free ports, lab hosts and intruders on loopback."""
import json
import os
import random
import select
import signal
import socket
import subprocess
import sys
from pathlib import Path

SERVER_PREFIX = '44.53.00.5f.45.50.52.4f.53.49.4d.41'  # config/dds/fastdds_lab_server.xml
PROBE = Path(__file__).resolve().parent / 'dds_probe.py'
TCP_LISTEN = '0A'  # the state column of /proc/net/tcp


def sockets_of(pid, table):
    """Local addresses of the sockets of one /proc/net table ('udp', 'tcp', ...) that process pid holds, as
    (address, state) pairs: what `ss -anp` shows for it."""
    inodes = set()
    for fd in os.listdir(f'/proc/{pid}/fd'):
        try:
            target = os.readlink(f'/proc/{pid}/fd/{fd}')
        except OSError:
            continue
        if target.startswith('socket:['):
            inodes.add(target[8:-1])
    found = []
    with open(f'/proc/{pid}/net/{table}') as handle:
        next(handle)
        for line in handle:
            fields = line.split()
            if fields[9] in inodes:
                found.append((decode_address(fields[1]), fields[3]))
    return found


def udp_sockets_of(pid):
    return [address for table in ('udp', 'udp6') for address, _ in sockets_of(pid, table)]


def decode_address(field):
    host, port = field.split(':')
    if len(host) == 8:  # IPv4, little-endian hex
        octets = [str(int(host[i:i + 2], 16)) for i in (6, 4, 2, 0)]
        return f'{".".join(octets)}:{int(port, 16)}'
    return f'[{host}]:{int(port, 16)}'


def free_port(low=None, high=None):
    """A TCP port on 127.0.0.1 that nothing listens on now: the kernel's pick, or one in [low, high)."""
    for _ in range(200):
        port = random.randrange(low, high) if low else 0
        with socket.socket() as probe:
            try:
                probe.bind(('127.0.0.1', port))
            except OSError:
                continue
            return probe.getsockname()[1]
    raise RuntimeError(f'no free port in [{low}, {high})')


def lab_host_env(certs, server_port):
    """The environment scripts/ros_env.sh gives a process of lab host `certs` (FOOTPAD_DDS=lab on loopback)."""
    from footpad_robot.lab_network import lab_environment

    settings = {'FOOTPAD_DDS': 'lab', 'FOOTPAD_LAB_CERTS': str(certs),
                'FOOTPAD_LAB_SERVER': f'127.0.0.1:{server_port}'}
    exports = lab_environment(settings)
    env = {name: value for name, value in {**os.environ, **settings, **exports}.items()}
    for name, value in exports.items():
        if value is None:
            env.pop(name, None)
    return env


def write_intruder_profile(path, server_port, listening_port, tls=''):
    """A Fast DDS profile that an outsider who knows the lab's discovery server could write: TCP to the
    server as a super client (which would learn the whole graph), a listening port below every port the lab's
    nodes get from the kernel (so the outsider is the side that connects to them), and the tls section given
    ('' for plain TCP)."""
    path.write_text(f'''<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
  <transport_descriptors><transport_descriptor>
    <transport_id>outsider</transport_id><type>TCPv4</type>
    <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
    <listening_ports><port>{listening_port}</port></listening_ports>
    {tls}
  </transport_descriptor></transport_descriptors>
  <participant profile_name="outsider" is_default_profile="true"><rtps>
    <userTransports><transport_id>outsider</transport_id></userTransports>
    <useBuiltinTransports>false</useBuiltinTransports>
    <builtin><discovery_config>
      <discoveryProtocol>SUPER_CLIENT</discoveryProtocol>
      <discoveryServersList><RemoteServer prefix="{SERVER_PREFIX}"><metatrafficUnicastLocatorList><locator>
        <tcpv4><address>127.0.0.1</address><physical_port>{server_port}</physical_port><port>{server_port}</port></tcpv4>
      </locator></metatrafficUnicastLocatorList></RemoteServer></discoveryServersList>
    </discovery_config></builtin>
  </rtps></participant>
</profiles></dds>
''')
    return path


def profile_env(profile):
    """The test environment with another Fast DDS profile."""
    return {**os.environ, 'FASTRTPS_DEFAULT_PROFILES_FILE': str(profile), 'FASTDDS_DEFAULT_PROFILES_FILE': str(profile)}


class Probe:
    """test/dds_probe.py in a process of its own: a participant trying to use the robot (see its docstring)."""

    def __init__(self, name, env, *args, log_dir):
        self.name = name
        self.log_path = Path(log_dir) / f'probe_{name}.log'
        self._log = open(self.log_path, 'wb')
        self.process = subprocess.Popen([sys.executable, str(PROBE), '--name', name, *map(str, args)],
                                        stdout=subprocess.PIPE, stderr=self._log, env=env, text=True)

    def wait_for_event(self, timeout):
        """Until the probe says its --until-... condition is met; False if it did not within timeout."""
        ready, _, _ = select.select([self.process.stdout], [], [], timeout)
        while ready:
            line = self.process.stdout.readline()
            if not line:
                return False
            if '"event"' in line:
                return True
            ready, _, _ = select.select([self.process.stdout], [], [], timeout)
        return False

    def result(self, timeout=60.0, stop=False) -> dict:
        """Its JSON line, once it exits (at once with stop=True: SIGTERM ends its run)."""
        if stop and self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
        try:
            out, _ = self.process.communicate(timeout=timeout)
        finally:
            if self.process.poll() is None:
                self.process.kill()
                self.process.wait()
            self._log.close()
        lines = [line for line in out.splitlines() if line.startswith('{')]
        assert lines, f'{self.name}: no result (exit {self.process.returncode}); log:\n{self.log_path.read_text()}'
        return json.loads(lines[-1])
