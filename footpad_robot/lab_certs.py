"""lab_certs: the lab network's certificate authority and one certificate set per host (FOOTPAD_DDS=lab).

    lab_certs init DIR HOST...   a new CA in DIR/ca and a set for each HOST in DIR/hosts/HOST
    lab_certs add DIR HOST...    more hosts, signed by the CA already in DIR
    lab_certs check FOLDER       is FOLDER a usable host set? (what scripts/ros_env.sh runs)

A host set is the folder FOOTPAD_LAB_CERTS names on that host: ca.pem (the lab's CA certificate), host.pem
(this host's certificate) and host.key (its private key, readable by its owner only). DIR/ca/ca.key signs new
hosts and must never leave the machine where certificates are made: whoever holds it can let anyone in.
Keys are ECDSA P-256; certificates carry the host name (and --ip addresses) and are good for server and
client authentication, since every lab host both accepts and opens TLS connections.
"""
import argparse
import datetime
import ipaddress
import os
import re
import sys
from dataclasses import dataclass
from pathlib import Path

from cryptography import x509
from cryptography.exceptions import InvalidSignature
from cryptography.hazmat.primitives import hashes, serialization
from cryptography.hazmat.primitives.asymmetric import ec
from cryptography.x509.oid import ExtendedKeyUsageOID, NameOID

CA_FILE, HOST_CERT_FILE, HOST_KEY_FILE = 'ca.pem', 'host.pem', 'host.key'
CA_KEY_FILE = 'ca.key'
HOST_NAME = re.compile(r'^[A-Za-z0-9][A-Za-z0-9._-]{0,62}$')
CA_DAYS, HOST_DAYS = 3650, 730
LOOSE_KEY_BITS = 0o077  # a private key any other user can read (or write) is refused


class CertificateError(ValueError):
    """A host set that would not work, or would not be safe, with the reason in words."""


@dataclass(frozen=True)
class Authority:
    certificate: x509.Certificate
    key: ec.EllipticCurvePrivateKey


def _now() -> datetime.datetime:
    return datetime.datetime.now(datetime.timezone.utc)


def _name(common_name: str) -> x509.Name:
    return x509.Name([x509.NameAttribute(NameOID.ORGANIZATION_NAME, 'footpad_robot lab'),
                      x509.NameAttribute(NameOID.COMMON_NAME, common_name)])


def new_authority(lab_name: str = '', days: int = CA_DAYS) -> Authority:
    # A CA name of its own per lab (default: with its creation time), so two labs' CAs are told apart in logs.
    lab_name = lab_name or f'footpad_robot lab CA {_now():%Y-%m-%d %H:%M:%S}'
    key = ec.generate_private_key(ec.SECP256R1())
    now = _now()
    certificate = (
        x509.CertificateBuilder()
        .subject_name(_name(lab_name)).issuer_name(_name(lab_name))
        .public_key(key.public_key()).serial_number(x509.random_serial_number())
        .not_valid_before(now - datetime.timedelta(minutes=5)).not_valid_after(now + datetime.timedelta(days=days))
        .add_extension(x509.BasicConstraints(ca=True, path_length=0), critical=True)
        .add_extension(x509.KeyUsage(digital_signature=False, content_commitment=False, key_encipherment=False,
                                     data_encipherment=False, key_agreement=False, key_cert_sign=True,
                                     crl_sign=True, encipher_only=False, decipher_only=False), critical=True)
        .add_extension(x509.SubjectKeyIdentifier.from_public_key(key.public_key()), critical=False)
        .sign(key, hashes.SHA256()))
    return Authority(certificate, key)


def issue_host(authority: Authority, host: str, ip_addresses=(), days: int = HOST_DAYS):
    """(certificate, key) of one lab host, signed by the authority."""
    if not HOST_NAME.match(host):
        raise CertificateError(f'host name {host!r}: use letters, digits, ".", "_" or "-" (at most 63)')
    key = ec.generate_private_key(ec.SECP256R1())
    names = [x509.DNSName(host)] + [x509.IPAddress(ipaddress.ip_address(ip)) for ip in ip_addresses]
    now = _now()
    ca_key_id = authority.certificate.extensions.get_extension_for_class(x509.SubjectKeyIdentifier).value
    certificate = (
        x509.CertificateBuilder()
        .subject_name(_name(host)).issuer_name(authority.certificate.subject)
        .public_key(key.public_key()).serial_number(x509.random_serial_number())
        .not_valid_before(now - datetime.timedelta(minutes=5)).not_valid_after(now + datetime.timedelta(days=days))
        .add_extension(x509.BasicConstraints(ca=False, path_length=None), critical=True)
        .add_extension(x509.KeyUsage(digital_signature=True, content_commitment=False, key_encipherment=False,
                                     data_encipherment=False, key_agreement=True, key_cert_sign=False,
                                     crl_sign=False, encipher_only=False, decipher_only=False), critical=True)
        .add_extension(x509.ExtendedKeyUsage([ExtendedKeyUsageOID.SERVER_AUTH, ExtendedKeyUsageOID.CLIENT_AUTH]),
                       critical=False)
        .add_extension(x509.SubjectAlternativeName(names), critical=False)
        .add_extension(x509.AuthorityKeyIdentifier.from_issuer_subject_key_identifier(ca_key_id), critical=False)
        .sign(authority.key, hashes.SHA256()))
    return certificate, key


def _pem(certificate: x509.Certificate) -> bytes:
    return certificate.public_bytes(serialization.Encoding.PEM)


def _write(path: Path, data: bytes, private: bool = False):
    """Write a file; a private one is created with mode 0600 so the key is never readable by others."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.exists():
        raise CertificateError(f'{path} exists already: not overwriting it')
    descriptor = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600 if private else 0o644)
    with os.fdopen(descriptor, 'wb') as handle:
        handle.write(data)


def _private_pem(key) -> bytes:
    return key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                             serialization.NoEncryption())


def write_authority(directory: Path, authority: Authority):
    _write(directory / 'ca' / CA_FILE, _pem(authority.certificate))
    _write(directory / 'ca' / CA_KEY_FILE, _private_pem(authority.key), private=True)


def load_authority(directory: Path) -> Authority:
    ca_dir = directory / 'ca'
    try:
        certificate = x509.load_pem_x509_certificate((ca_dir / CA_FILE).read_bytes())
        key = serialization.load_pem_private_key((ca_dir / CA_KEY_FILE).read_bytes(), password=None)
    except (OSError, ValueError) as error:
        raise CertificateError(f'no usable CA in {ca_dir}: {error}') from None
    return Authority(certificate, key)


def write_host(directory: Path, authority: Authority, host: str, ip_addresses=()) -> Path:
    """Write the host set DIR/hosts/HOST and return its folder (the FOOTPAD_LAB_CERTS of that host)."""
    folder = directory / 'hosts' / host
    if folder.exists():
        raise CertificateError(f'{folder} exists already: not overwriting it')
    certificate, key = issue_host(authority, host, ip_addresses)
    _write(folder / CA_FILE, _pem(authority.certificate))
    _write(folder / HOST_CERT_FILE, _pem(certificate))
    _write(folder / HOST_KEY_FILE, _private_pem(key), private=True)
    return folder


def check_host_set(folder: Path) -> str:
    """Raise CertificateError unless folder holds a usable host set; return a one-line description of it."""
    folder = Path(folder)
    paths = {name: folder / name for name in (CA_FILE, HOST_CERT_FILE, HOST_KEY_FILE)}
    missing = [str(path) for path in paths.values() if not path.is_file()]
    if missing:
        raise CertificateError(f'missing: {", ".join(missing)} (lab_certs init/add makes them)')
    mode = paths[HOST_KEY_FILE].stat().st_mode
    if mode & LOOSE_KEY_BITS:
        raise CertificateError(f'{paths[HOST_KEY_FILE]} is readable by others (mode {mode & 0o777:o}): '
                               f'chmod 600 it')
    try:
        ca = x509.load_pem_x509_certificate(paths[CA_FILE].read_bytes())
        certificate = x509.load_pem_x509_certificate(paths[HOST_CERT_FILE].read_bytes())
        key = serialization.load_pem_private_key(paths[HOST_KEY_FILE].read_bytes(), password=None)
    except (OSError, ValueError, TypeError) as error:
        raise CertificateError(f'{folder}: unreadable certificate or key ({error})') from None
    if key.public_key() != certificate.public_key():
        raise CertificateError(f'{paths[HOST_KEY_FILE]} is not the key of {paths[HOST_CERT_FILE]}')
    try:
        certificate.verify_directly_issued_by(ca)
    except (ValueError, TypeError, InvalidSignature):
        raise CertificateError(f'{paths[HOST_CERT_FILE]} was not signed by the CA in {paths[CA_FILE]}') from None
    now = _now()
    for label, cert in (('CA certificate', ca), ('host certificate', certificate)):
        if not cert.not_valid_before_utc <= now <= cert.not_valid_after_utc:
            raise CertificateError(f'the {label} is valid only from {cert.not_valid_before_utc:%Y-%m-%d} to '
                                   f'{cert.not_valid_after_utc:%Y-%m-%d}')
    host = certificate.subject.get_attributes_for_oid(NameOID.COMMON_NAME)[0].value
    return f'host {host}, CA "{ca.subject.rfc4514_string()}", valid to {certificate.not_valid_after_utc:%Y-%m-%d}'


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog='lab_certs', description=__doc__.split('\n')[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog='\n'.join(__doc__.split('\n')[2:]))
    commands = parser.add_subparsers(dest='command', required=True)
    for name, text in (('init', 'a new CA and host sets'), ('add', 'host sets signed by the existing CA')):
        command = commands.add_parser(name, help=text)
        command.add_argument('directory', type=Path)
        command.add_argument('hosts', nargs='+', metavar='HOST')
        command.add_argument('--ip', action='append', default=[], metavar='HOST=ADDRESS',
                             help='also name this address in HOST\'s certificate (repeatable)')
    commands.choices['init'].add_argument('--name', default='', help='the CA\'s name (default: with the date)')
    check = commands.add_parser('check', help='is this folder a usable host set?')
    check.add_argument('folder', type=Path)
    options = parser.parse_args(argv)
    try:
        if options.command == 'check':
            print(f'lab_certs: {options.folder}: {check_host_set(options.folder)}')
            return 0
        addresses = {}
        for item in options.ip:
            host, _, address = item.partition('=')
            try:
                ipaddress.ip_address(address)
            except ValueError:
                raise CertificateError(f'--ip {item!r}: expected HOST=ADDRESS, e.g. robot=192.168.1.10') from None
            addresses.setdefault(host, []).append(address)
        if options.command == 'init':
            authority = new_authority(options.name)
            write_authority(options.directory, authority)
        else:
            authority = load_authority(options.directory)
        for host in options.hosts:
            folder = write_host(options.directory, authority, host, addresses.get(host, ()))
            print(f'lab_certs: {folder}: copy this folder to {host}; there, FOOTPAD_LAB_CERTS is its path')
    except CertificateError as error:
        print(f'lab_certs: {error}', file=sys.stderr)
        return 2
    return 0


if __name__ == '__main__':
    sys.exit(main())
