"""The environment of a process on the secured lab network (FOOTPAD_DDS=lab), from the lab's three settings.

    FOOTPAD_LAB_CERTS    this host's certificate set: ca.pem, host.pem, host.key (lab_certs makes them)
    FOOTPAD_LAB_SERVER   the discovery server, ADDRESS[:PORT] (a host name works too; port default 42100)
    FOOTPAD_LAB_ADDRESS  this host's address on the lab network (default: the one that routes to the server)

    eval "$(python3 -m footpad_robot.lab_network)"   prints the exports (scripts/ros_env.sh runs this)

lab_environment() checks the settings and the certificate set and returns every variable the Fast DDS
profiles config/dds/fastdds_lab*.xml and OpenSSL read; a LabSettingsError says which setting is wrong and why.
"""
import ipaddress
import os
import shlex
import socket
import sys
from pathlib import Path

from footpad_robot.lab_certs import CertificateError, check_host_set
from footpad_robot.paths import config_path

DEFAULT_SERVER_PORT = 42100
NODE_PROFILE, SERVER_PROFILE, OPENSSL_CONFIG = 'fastdds_lab.xml', 'fastdds_lab_server.xml', 'openssl_lab.cnf'
# Read by Fast DDS besides our profile; unset so that nothing else decides where discovery goes.
UNSET = ('ROS_DISCOVERY_SERVER', 'ROS_SUPER_CLIENT')


class LabSettingsError(ValueError):
    """A FOOTPAD_LAB_* setting that cannot work, with the reason in words."""


def _ipv4(host: str, setting: str) -> str:
    try:
        return str(ipaddress.IPv4Address(host))
    except ValueError:
        pass
    try:
        return socket.gethostbyname(host)
    except OSError as error:
        raise LabSettingsError(f'{setting}: cannot resolve {host!r} to an IPv4 address ({error})') from None


def parse_server(value: str):
    """'ADDRESS[:PORT]' -> (IPv4 address, port)."""
    host, _, port_text = value.strip().partition(':')
    if not host:
        raise LabSettingsError('FOOTPAD_LAB_SERVER is not set: the discovery server as ADDRESS[:PORT], '
                               f'e.g. 192.168.1.10:{DEFAULT_SERVER_PORT}')
    try:
        port = int(port_text) if port_text else DEFAULT_SERVER_PORT
    except ValueError:
        port = 0
    if not 1 <= port <= 65535:
        raise LabSettingsError(f'FOOTPAD_LAB_SERVER={value!r}: the port must be a number in 1..65535')
    return _ipv4(host, 'FOOTPAD_LAB_SERVER'), port


def route_source(destination: str) -> str:
    """The local address the kernel sends from towards destination (a UDP connect sends no packet)."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
        probe.connect((destination, 9))
        return probe.getsockname()[0]


def check_local(address: str):
    """Raise unless address belongs to this host (binding to it would fail otherwise)."""
    try:
        with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
            probe.bind((address, 0))
    except OSError as error:
        raise LabSettingsError(f'FOOTPAD_LAB_ADDRESS={address}: not an address of this host ({error.strerror})') \
            from None


def lab_environment(environ=os.environ) -> dict:
    """The variables to export (value None: unset) for a process on the lab network."""
    certs_text = environ.get('FOOTPAD_LAB_CERTS', '')
    if not certs_text:
        raise LabSettingsError('FOOTPAD_LAB_CERTS is not set: the folder with this host\'s ca.pem, host.pem and '
                               'host.key (lab_certs init/add makes them; docs/lab_network.md)')
    certs = Path(certs_text).expanduser().resolve()
    try:
        check_host_set(certs)
    except CertificateError as error:
        raise LabSettingsError(f'FOOTPAD_LAB_CERTS={certs_text}: {error}') from None
    server_address, server_port = parse_server(environ.get('FOOTPAD_LAB_SERVER', ''))
    address_text = environ.get('FOOTPAD_LAB_ADDRESS', '')
    address = _ipv4(address_text, 'FOOTPAD_LAB_ADDRESS') if address_text else route_source(server_address)
    check_local(address)
    if ipaddress.IPv4Address(server_address).is_loopback != ipaddress.IPv4Address(address).is_loopback:
        raise LabSettingsError(f'FOOTPAD_LAB_ADDRESS={address} and FOOTPAD_LAB_SERVER={server_address}: one is a '
                               'loopback address and the other is not, so no node could reach the server')
    profile = str(config_path('dds', NODE_PROFILE))
    if not Path(profile).is_file():
        raise LabSettingsError(f'{profile} not found: is footpad_robot installed (scripts/ensure_venv.sh)?')
    exports = {
        'FOOTPAD_LAB_CERTS': str(certs),
        'FOOTPAD_LAB_ADDRESS': address,
        'FOOTPAD_LAB_SERVER_ADDRESS': server_address,
        'FOOTPAD_LAB_SERVER_PORT': str(server_port),
        # Fast DDS 2.x (Jazzy) reads FASTRTPS_DEFAULT_PROFILES_FILE; 3.x reads FASTDDS_DEFAULT_PROFILES_FILE.
        'FASTRTPS_DEFAULT_PROFILES_FILE': profile,
        'FASTDDS_DEFAULT_PROFILES_FILE': profile,
        # Not also a DEFAULT_FASTRTPS_PROFILES.xml that happens to lie in the working directory.
        'SKIP_DEFAULT_XML_FILE': '1',
        'OPENSSL_CONF': str(config_path('dds', OPENSSL_CONFIG)),
        # The rmw leaves the transports to the profile only with SYSTEM_DEFAULT (README, "DDS").
        'ROS_AUTOMATIC_DISCOVERY_RANGE': 'SYSTEM_DEFAULT',
    }
    exports.update({name: None for name in UNSET})
    return exports


def shell_exports(exports: dict) -> str:
    return '\n'.join(f'unset {name}' if value is None else f'export {name}={shlex.quote(value)}'
                     for name, value in exports.items())


def main(argv=None) -> int:
    try:
        print(shell_exports(lab_environment()))
    except LabSettingsError as error:
        print(f'FOOTPAD_DDS=lab: {error}', file=sys.stderr)
        return 2
    return 0


if __name__ == '__main__':
    sys.exit(main())
