"""lab_discovery_server: the secured lab network's discovery server (FOOTPAD_DDS=lab, docs/lab_network.md).

A ROS node whose DDS participant is the lab's Fast DDS discovery server (config/dds/fastdds_lab_server.xml):
it listens with TLS on FOOTPAD_LAB_SERVER, accepts only hosts with a certificate of the lab's CA, and tells
every node where the others are. One runs per lab, on the host FOOTPAD_LAB_SERVER names. It logs each node
that joins or leaves the lab. Started by hand (`lab_discovery_server`, `ros2 run footpad_robot
lab_discovery_server`) or by the scripts (scripts/lib/stack.sh) when FOOTPAD_LAB_SERVE=1.

Fast DDS' own fast-discovery-server tool is not used: given an XML profile it switches the built-in UDP
transports back on (measured: UDP sockets on 0.0.0.0 beside the TLS port), which would let anyone on the
subnet talk to the server in the clear.
"""
import os
import re
import sys
from pathlib import Path

from footpad_robot.lab_network import SERVER_PROFILE, LabSettingsError, check_local, lab_environment, parse_server
from footpad_robot.paths import config_path

GRAPH_CHECK_PERIOD_S = 1.0
REQUIRES_CLIENT_CERTIFICATES = re.compile(r'^\s*VerifyMode\s*=.*\bRequire\b', re.MULTILINE)


def server_environment(environ=os.environ) -> dict:
    """The lab environment with the server's profile instead of the nodes' one; refuses an unsafe OpenSSL set-up."""
    address, _ = parse_server(environ.get('FOOTPAD_LAB_SERVER', ''))
    try:
        check_local(address)
    except LabSettingsError:
        raise LabSettingsError(f'FOOTPAD_LAB_SERVER={address} is not an address of this host: run the server on '
                               'the host it names') from None
    exports = lab_environment(environ)
    openssl_config = Path(exports['OPENSSL_CONF'])
    if not REQUIRES_CLIENT_CERTIFICATES.search(openssl_config.read_text()):
        raise LabSettingsError(f'{openssl_config} does not require client certificates (VerifyMode ... Require)')
    profile = str(config_path('dds', SERVER_PROFILE))
    exports.update(FASTRTPS_DEFAULT_PROFILES_FILE=profile, FASTDDS_DEFAULT_PROFILES_FILE=profile)
    return exports


def create_server_node():
    """The node; rclpy is imported only here, since importing it loads Fast DDS and OpenSSL, which must find
    the lab environment already in place."""
    from rclpy.node import Node

    class LabDiscoveryServer(Node):
        def __init__(self):
            super().__init__('lab_discovery_server')
            self.known = set()
            self.get_logger().info(
                f'lab_discovery_server started: tls://{os.environ["FOOTPAD_LAB_SERVER_ADDRESS"]}:'
                f'{os.environ["FOOTPAD_LAB_SERVER_PORT"]}, certificates {os.environ["FOOTPAD_LAB_CERTS"]}')
            self.create_timer(GRAPH_CHECK_PERIOD_S, self.log_graph_changes)

        def log_graph_changes(self):
            nodes = {f'{namespace.rstrip("/")}/{name}' for name, namespace in
                     self.get_node_names_and_namespaces() if name != self.get_name()}
            for node in sorted(nodes - self.known):
                self.get_logger().info(f'joined: {node}')
            for node in sorted(self.known - nodes):
                self.get_logger().info(f'left: {node}')
            self.known = nodes

    return LabDiscoveryServer()


def main(args=None) -> int:
    try:
        exports = server_environment()
    except LabSettingsError as error:
        print(f'lab_discovery_server: {error}', file=sys.stderr)
        return 2
    # Fast DDS and OpenSSL read these when the participant is created, in this process.
    for name, value in exports.items():
        if value is None:
            os.environ.pop(name, None)
        else:
            os.environ[name] = value
    from footpad_robot.node_runner import run_node

    return run_node(create_server_node, args)


if __name__ == '__main__':
    sys.exit(main())
