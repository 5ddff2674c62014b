"""The secured lab network (FOOTPAD_DDS=lab) on loopback: hosts are processes with certificate sets of their own.

The robot host runs scripts/run_sim.sh (sim_node, driver_node in mode sim, controller_node, gas_sensor_node)
and, with FOOTPAD_LAB_SERVE=1, the lab's discovery server; the laptop drives the robot with cmd_vel. While it
does, six outsiders try to read odom and to command the driver: with the default profile, over plain TCP, over
TLS without a certificate or with another CA's certificate while checking nothing themselves (the strongest
attacker), and with the lab's own profile but another lab's certificates or none. Each outsider sends
drive_command with a frequency of its own, so any command of theirs that the driver applied would show in
actuation.
"""
import os
import re
import shutil
import signal
import subprocess
import time
import xml.etree.ElementTree as ElementTree

import pytest

from conftest import REPO
from dds_support import (TCP_LISTEN, Probe, free_port, lab_host_env, profile_env, sockets_of, udp_sockets_of,
                         write_intruder_profile)
from footpad_robot.lab_discovery_server import server_environment
from footpad_robot.lab_certs import CertificateError, check_host_set, main as lab_certs
from footpad_robot.lab_network import LabSettingsError, lab_environment, parse_server

MAX_SECONDS = 40.0  # a probe's run when what it waits for never comes
OUTSIDER_SECONDS = 8.0
DRIVE_SECONDS = 2.0  # a probe goes on this long after what it waited for (so that the other side sees it too)
CONTROLLER_FREQUENCY_HZ = 160.0  # config/calibration tethered_paper_160: what the controller commands
FAST_DDS = '{http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles}'


@pytest.fixture(scope='module')
def certificates(tmp_path_factory):
    root = tmp_path_factory.mktemp('lab_certs')
    assert lab_certs(['init', str(root / 'lab'), 'server', 'robot', 'laptop']) == 0
    assert lab_certs(['init', str(root / 'other_lab'), 'intruder']) == 0
    (root / 'empty').mkdir()
    return {'lab': root / 'lab' / 'hosts', 'other': root / 'other_lab' / 'hosts' / 'intruder',
            'empty': root / 'empty'}


# Fast DDS 2.14.5 over TLS leaves about one node start in 25 connected but never joined (docs/lab_network.md);
# restarting the stack joins it, as an operator would: the fixture tries twice, and says so.
JOIN_ATTEMPTS = 2
JOIN_WAIT_S = 30.0  # after every node has started; joins take 0-3 s here


class LabStack:
    """scripts/run_sim.sh on the robot host, which runs the lab's discovery server too (FOOTPAD_LAB_SERVE=1)."""

    def __init__(self, certificates, logs):
        self.logs = logs
        self.port = free_port()
        env = {name: value for name, value in os.environ.items() if not name.startswith(('FASTRTPS_', 'FASTDDS_'))}
        env.update(FOOTPAD_DDS='lab', FOOTPAD_LAB_CERTS=str(certificates['lab'] / 'robot'),
                   FOOTPAD_LAB_SERVER=f'127.0.0.1:{self.port}', FOOTPAD_LAB_SERVE='1')
        with open(logs / 'run_sim.stderr', 'wb') as stderr:
            self.script = subprocess.Popen([str(REPO / 'scripts' / 'run_sim.sh'), '--logs', str(logs)], env=env,
                                           stdout=subprocess.DEVNULL, stderr=stderr, start_new_session=True)
        self.pids = {}
        self.server_log = logs / 'lab_discovery_server.log'

    def not_joined(self):
        """The robot nodes that did not join the lab (after every node started)."""
        expected = {'lab_discovery_server': r'lab_discovery_server started: tls://127\.0\.0\.1', 'sim_node': 'started',
                    'driver_node': 'started', 'controller_node': 'started'}
        deadline = time.monotonic() + 120.0
        while expected and time.monotonic() < deadline and self.script.poll() is None:
            for name, pattern in list(expected.items()):
                log = self.logs / f'{name}.log'
                if log.exists() and re.search(pattern, log.read_text(errors='replace')):
                    del expected[name]
            time.sleep(0.2)
        stack = (self.logs / 'run_sim.stderr').read_text()
        assert not expected, f'run_sim.sh: no {sorted(expected)} (exit {self.script.poll()}):\n{stack}'
        self.pids = self.started_pids()
        robot_nodes = ('sim_node', 'driver_node', 'controller_node', 'gas_sensor_node')
        deadline = time.monotonic() + JOIN_WAIT_S
        missing = robot_nodes
        while missing and time.monotonic() < deadline:
            missing = [node for node in robot_nodes if f'joined: /{node}' not in self.server_log.read_text()]
            time.sleep(0.2)
        return missing

    def started_pids(self):
        """name -> pid of every node run_sim.sh says it started so far."""
        return {name: int(pid) for name, pid in re.findall(r'started (\S+) \(pid (\d+)',
                                                          (self.logs / 'run_sim.stderr').read_text())}

    def stop(self):
        # Every node at once (the script would stop them one after another, each taking up to a few seconds
        # to close its TLS connections), then the script, which reaps them.
        self.pids.update(self.started_pids())
        signal_all(self.pids.values(), signal.SIGINT)
        os.killpg(self.script.pid, signal.SIGINT)
        try:
            self.script.wait(30)
        except subprocess.TimeoutExpired:
            signal_all([self.script.pid, *self.pids.values()], signal.SIGKILL)
            self.script.wait()


@pytest.fixture(scope='module')
def lab(certificates, tmp_path_factory):
    for attempt in range(1, JOIN_ATTEMPTS + 1):
        stack = LabStack(certificates, tmp_path_factory.mktemp('lab_logs'))
        try:
            missing = stack.not_joined()
        except BaseException:
            stack.stop()
            raise
        if not missing:
            break
        stack.stop()
        message = f'attempt {attempt}: {missing} never joined the lab:\n{stack.server_log.read_text()}'
        assert attempt < JOIN_ATTEMPTS, message
        print(message + 'restarting the stack')
    try:
        yield {'port': stack.port, 'pids': stack.pids, 'server_log': stack.server_log, 'certificates': certificates}
    finally:
        stack.stop()


def signal_all(pids, sig):
    for pid in pids:
        try:
            os.kill(pid, sig)
        except ProcessLookupError:
            pass


def outsiders(lab, tmp_path):
    """name -> environment of each outsider."""
    other = lab['certificates']['other']
    foreign_tls = (f'<tls><cert_chain_file>{other}/host.pem</cert_chain_file><private_key_file>{other}/host.key'
                   '</private_key_file><verify_mode><verify>VERIFY_NONE</verify></verify_mode></tls>')
    crafted = {'plain_tcp': '', 'tls_without_certificate': '<tls><verify_mode><verify>VERIFY_NONE</verify>'
               '</verify_mode></tls>', 'tls_other_ca_checking_nothing': foreign_tls}
    envs = {'default_profile': dict(os.environ)}
    for name, tls in crafted.items():
        profile = write_intruder_profile(tmp_path / f'{name}.xml', lab['port'], free_port(20000, 30000), tls)
        envs[name] = profile_env(profile)
    envs['lab_profile_other_ca'] = lab_host_env(other, lab['port'])
    # The lab's profile with no certificate files at all (what lab_network refuses; Fast DDS itself goes on).
    without = lab_host_env(lab['certificates']['lab'] / 'laptop', lab['port'])
    without['FOOTPAD_LAB_CERTS'] = str(lab['certificates']['empty'])
    envs['lab_profile_without_certificates'] = without
    return envs


def test_lab_hosts_drive_the_robot_and_outsiders_neither_see_odom_nor_command_the_driver(lab, tmp_path):
    laptop = Probe('laptop', lab_host_env(lab['certificates']['lab'] / 'laptop', lab['port']),
                   '--seconds', MAX_SECONDS, '--publish', 'cmd_vel', '--until-applied', CONTROLLER_FREQUENCY_HZ,
                   '--linger', MAX_SECONDS, log_dir=tmp_path)
    assert laptop.wait_for_event(MAX_SECONDS), f'the laptop never drove the robot: {laptop.result(stop=True)}'
    # While the laptop drives, the outsiders try for OUTSIDER_SECONDS: a lab host needs about 1.5 s on a
    # quiet machine to find and drive the robot; an outsider with a permissive peer is in within 3 s
    # (test_without_the_openssl_configuration_...).
    signatures, probes = {}, []
    for index, (name, env) in enumerate(outsiders(lab, tmp_path).items()):
        signatures[name] = 301.0 + index
        probes.append(Probe(name, env, '--seconds', OUTSIDER_SECONDS, '--publish', 'drive_command',
                            '--frequency', signatures[name], log_dir=tmp_path))
    results = {probe.name: probe.result() for probe in probes}
    driven = laptop.result(stop=True)

    assert driven['seen']['odom'] > 10, driven
    assert driven['moved_m'] > 0.005, driven
    assert driven['applied_frequencies_hz'] == [CONTROLLER_FREQUENCY_HZ], \
        f'the driver applied someone else\'s command: {driven}'
    assert {'sim_node', 'driver_node', 'controller_node'} <= set(driven['nodes']), driven
    for name, result in results.items():
        assert result['seen']['odom'] == 0 and result['seen']['actuation'] == 0, (name, result)
        assert result['commanded_frequencies_hz'] == [signatures[name]], (name, result)  # its own only
        # Only itself, and (for the default profile) the test run's own nodes in this process, which live in
        # the test's ROS domain on loopback by design: no lab node.
        assert set(result['nodes']) - {name, f'test_{os.getpid()}'} == set(), (name, result)
    server_log = lab['server_log'].read_text()
    assert 'joined: /laptop' in server_log
    assert not [name for name in results if f'joined: /{name}' in server_log], server_log


def test_lab_nodes_hold_no_udp_socket_and_tcp_only_on_the_lab_address(lab):
    for name in ('sim_node', 'lab_discovery_server'):
        pid = lab['pids'][name]
        assert udp_sockets_of(pid) == [], name
        tcp = sockets_of(pid, 'tcp') + sockets_of(pid, 'tcp6')
        assert tcp and all(address.startswith('127.0.0.1:') for address, _ in tcp), (name, tcp)
    listening = [address for address, state in sockets_of(lab['pids']['lab_discovery_server'], 'tcp')
                 if state == TCP_LISTEN]
    assert listening == [f'127.0.0.1:{lab["port"]}'], listening


def test_the_server_sets_up_its_profile_and_openssl_from_the_three_settings_alone(certificates):
    """As `ros2 run footpad_robot lab_discovery_server` on a full install, without scripts/ros_env.sh."""
    exports = server_environment({'FOOTPAD_LAB_CERTS': str(certificates['lab'] / 'server'),
                                  'FOOTPAD_LAB_SERVER': '127.0.0.1:42555'})
    assert exports['FASTRTPS_DEFAULT_PROFILES_FILE'].endswith('config/dds/fastdds_lab_server.xml')
    assert exports['OPENSSL_CONF'].endswith('config/dds/openssl_lab.cnf')
    with pytest.raises(LabSettingsError, match='run the server on the host it names'):
        server_environment({'FOOTPAD_LAB_CERTS': str(certificates['lab'] / 'server'),
                            'FOOTPAD_LAB_SERVER': '192.0.2.77', 'FOOTPAD_LAB_ADDRESS': '127.0.0.1'})


def test_without_the_openssl_configuration_fast_dds_tls_lets_outsiders_in(certificates, tmp_path):
    """Why config/dds/openssl_lab.cnf exists: Fast DDS 2.14 never asks the connecting side for a
    certificate. A server and a node with the lab's certificates but without OPENSSL_CONF accept an outsider
    that has none; if this test fails, Fast DDS has started to check, and the README and docs must say so."""
    port = free_port()
    server_env = lab_host_env(certificates['lab'] / 'server', port)
    server_env['FASTRTPS_DEFAULT_PROFILES_FILE'] = server_env['FASTDDS_DEFAULT_PROFILES_FILE'] = \
        server_env['FASTRTPS_DEFAULT_PROFILES_FILE'].replace('fastdds_lab.xml', 'fastdds_lab_server.xml')
    node_env = lab_host_env(certificates['lab'] / 'robot', port)
    for env in (server_env, node_env):
        del env['OPENSSL_CONF']
    outsider = profile_env(write_intruder_profile(
        tmp_path / 'outsider.xml', port, free_port(20000, 30000),
        '<tls><verify_mode><verify>VERIFY_NONE</verify></verify_mode></tls>'))
    server = Probe('server', server_env, '--seconds', MAX_SECONDS, log_dir=tmp_path)
    node = Probe('node', node_env, '--seconds', MAX_SECONDS, '--publish', 'drive_command', '--frequency', 160,
                 '--until-commanded', 302, '--linger', DRIVE_SECONDS, log_dir=tmp_path)
    intruder = Probe('outsider', outsider, '--seconds', MAX_SECONDS, '--publish', 'drive_command',
                     '--frequency', 302, '--until-commanded', 160, '--linger', DRIVE_SECONDS, log_dir=tmp_path)
    node_result, outsider_result = node.result(), intruder.result()
    server.result(stop=True)
    assert 302.0 in node_result['commanded_frequencies_hz'], node_result
    assert 160.0 in outsider_result['commanded_frequencies_hz'], outsider_result


def transport(profile):
    descriptor = ElementTree.parse(profile).getroot().find(f'.//{FAST_DDS}transport_descriptor')
    return {element.tag.replace(FAST_DDS, ''): (element.text or '').strip() for element in descriptor.iter()}


def test_server_and_node_profiles_use_the_same_tls_transport():
    node, server = (transport(REPO / 'config' / 'dds' / name) for name in ('fastdds_lab.xml',
                                                                           'fastdds_lab_server.xml'))
    assert node.pop('address') == '${FOOTPAD_LAB_ADDRESS}' and server.pop('address') == '${FOOTPAD_LAB_SERVER_ADDRESS}'
    assert node.pop('port') == '0' and server.pop('port') == '${FOOTPAD_LAB_SERVER_PORT}'
    assert node == server


def test_lab_certs_check_names_what_is_wrong(certificates, tmp_path):
    assert 'host robot' in check_host_set(certificates['lab'] / 'robot')
    mixed = tmp_path / 'mixed'
    shutil.copytree(certificates['lab'] / 'laptop', mixed)
    shutil.copy(certificates['other'] / 'ca.pem', mixed / 'ca.pem')
    with pytest.raises(CertificateError, match='not signed by the CA'):
        check_host_set(mixed)
    loose = tmp_path / 'loose'
    shutil.copytree(certificates['lab'] / 'laptop', loose)
    (loose / 'host.key').chmod(0o644)
    with pytest.raises(CertificateError, match='readable by others'):
        check_host_set(loose)
    with pytest.raises(CertificateError, match='missing'):
        check_host_set(certificates['empty'])
    assert lab_certs(['add', str(certificates['lab'].parent), 'robot']) == 2  # never overwrites a host


@pytest.mark.parametrize('server,expected', [('127.0.0.1', ('127.0.0.1', 42100)), ('localhost:4000', ('127.0.0.1', 4000))])
def test_server_setting_takes_address_and_optional_port(server, expected):
    assert parse_server(server) == expected


@pytest.mark.parametrize('settings,message', [
    ({}, 'FOOTPAD_LAB_CERTS is not set'),
    ({'FOOTPAD_LAB_CERTS': 'CERTS'}, 'FOOTPAD_LAB_SERVER is not set'),
    ({'FOOTPAD_LAB_CERTS': 'CERTS', 'FOOTPAD_LAB_SERVER': '127.0.0.1:0'}, 'port must be'),
    ({'FOOTPAD_LAB_CERTS': 'CERTS', 'FOOTPAD_LAB_SERVER': '127.0.0.1', 'FOOTPAD_LAB_ADDRESS': '192.0.2.77'},
     'not an address of this host'),
    ({'FOOTPAD_LAB_CERTS': 'EMPTY', 'FOOTPAD_LAB_SERVER': '127.0.0.1'}, 'missing'),
])
def test_lab_settings_are_refused_with_the_reason(certificates, settings, message):
    paths = {'CERTS': str(certificates['lab'] / 'robot'), 'EMPTY': str(certificates['empty'])}
    settings = {name: paths.get(value, value) for name, value in settings.items()}
    with pytest.raises(LabSettingsError, match=message):
        lab_environment(settings)


def ros_env(**settings):
    """What scripts/ros_env.sh leaves in the environment, and what it printed."""
    env = {name: value for name, value in os.environ.items() if not name.startswith(('FOOTPAD_', 'FAST'))}
    done = subprocess.run(['bash', '-c', 'source scripts/ros_env.sh && env'], cwd=REPO, capture_output=True,
                          text=True, env={**env, **settings}, check=True)
    return dict(line.split('=', 1) for line in done.stdout.splitlines() if '=' in line), done.stderr


def test_ros_env_lab_mode_sets_the_lab_profile_and_openssl_configuration(certificates):
    env, _ = ros_env(FOOTPAD_DDS='lab', FOOTPAD_LAB_CERTS=str(certificates['lab'] / 'robot'),
                     FOOTPAD_LAB_SERVER='127.0.0.1:42333')
    assert env['FASTRTPS_DEFAULT_PROFILES_FILE'].endswith('config/dds/fastdds_lab.xml')
    assert env['OPENSSL_CONF'].endswith('config/dds/openssl_lab.cnf')
    assert (env['FOOTPAD_LAB_SERVER_ADDRESS'], env['FOOTPAD_LAB_SERVER_PORT'], env['FOOTPAD_LAB_ADDRESS']) == \
        ('127.0.0.1', '42333', '127.0.0.1')


@pytest.mark.parametrize('settings,message', [
    ({'FOOTPAD_DDS': 'lab'}, 'FOOTPAD_LAB_CERTS is not set'),
    ({'FOOTPAD_DDS': 'networks'}, 'none of localhost, lab, network'),
])
def test_ros_env_keeps_dds_on_this_machine_when_the_choice_cannot_be_applied(settings, message):
    env, printed = ros_env(**settings)
    assert env['FASTRTPS_DEFAULT_PROFILES_FILE'].endswith('config/dds/fastdds_localhost.xml')
    assert 'OPENSSL_CONF' not in env or not env['OPENSSL_CONF'].endswith('openssl_lab.cnf')
    assert re.search(message, printed), printed
