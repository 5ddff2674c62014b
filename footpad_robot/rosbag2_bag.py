"""rosbag2 bag folders with MCAP storage, written the way Jazzy's `ros2 bag record -s mcap` writes them (no rclpy).

rosbag2 is not on PyPI, so the recorder writes its format itself. A bag is a folder:

    <bag>/metadata.yaml      rosbag2_bagfile_information, metadata version 9 (what Jazzy writes and reads)
    <bag>/<bag>_0.mcap       the messages

and the MCAP file follows rosbag2_storage_mcap's conventions: profile `ros2`; one schema per type, encoding
`ros2msg` (the type's .msg text and its dependencies); one channel per topic, message encoding `cdr`, with the
channel metadata `offered_qos_profiles` (the YAML text of every publisher's QoS, so `ros2 bag play` offers the
same QoS again) and `topic_type_hash` (RIHS01_...); each message's log time is when it was received and its
publish time when it was sent; a metadata record `rosbag2` whose `serialized_metadata` is the bag's metadata
(rosbag2 reads the bag from it when metadata.yaml is missing). Chunks are zstd-compressed: rosbag2's MCAP
reader, rosbags and Foxglove read them; rosbag2's own `compression_format` (whole-file or per-message
compression) stays empty.

QoS profiles are plain dicts here (`qos_dict` makes one from any object with rclpy's QoSProfile attributes), in
version 9's form: policies by name (keep_last, reliable, transient_local, automatic, unknown), durations as
{sec, nsec} with 9223372036.854775807 s for infinite.
"""
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List, Optional, Sequence

import yaml
from mcap.writer import CompressionType, Writer

from footpad_robot.bounded_files import InputFileError, load_yaml_mapping, schema_errors

METADATA_VERSION = 9
METADATA_FILE = 'metadata.yaml'
STORAGE_ID = 'mcap'
ROS_DISTRO = 'jazzy'
SERIALIZATION_FORMAT = 'cdr'
INFINITE_NS = 9223372036854775807  # RMW_DURATION_INFINITE
NS_PER_S = 1_000_000_000


def _duration(nanoseconds: int) -> dict:
    return {'sec': int(nanoseconds) // NS_PER_S, 'nsec': int(nanoseconds) % NS_PER_S}


def _policy(value) -> str:
    """rclpy's enum member (HistoryPolicy.KEEP_LAST) -> rmw's name (keep_last), as rosbag2 writes it."""
    return value.name.lower()


def qos_dict(profile) -> dict:
    """One QoS profile (an rclpy QoSProfile or anything with its attributes) in rosbag2's version-9 form."""
    return {
        'history': _policy(profile.history),
        'depth': int(profile.depth),
        'reliability': _policy(profile.reliability),
        'durability': _policy(profile.durability),
        'deadline': _duration(profile.deadline.nanoseconds),
        'lifespan': _duration(profile.lifespan.nanoseconds),
        'liveliness': _policy(profile.liveliness),
        'liveliness_lease_duration': _duration(profile.liveliness_lease_duration.nanoseconds),
        'avoid_ros_namespace_conventions': bool(profile.avoid_ros_namespace_conventions),
    }


def qos_profiles_text(profiles: Sequence[dict]) -> str:
    """The channel metadata `offered_qos_profiles`: a YAML list of the profiles, as text."""
    return yaml.safe_dump(list(profiles), sort_keys=False, default_flow_style=False) if profiles else ''


@dataclass
class _Topic:
    name: str
    type_name: str
    channel_id: int
    offered_qos_profiles: List[dict]
    type_description_hash: str
    message_count: int = 0


class BagWriter:
    """Writes one bag folder: add_topic, write, close. The folder must not exist yet (rosbag2 refuses to
    overwrite a bag too); its parents are created."""

    def __init__(self, folder):
        self.folder = Path(folder).expanduser()
        if self.folder.exists():
            raise FileExistsError(f'{self.folder}: exists already; a bag is written to a new folder')
        self.folder.mkdir(parents=True)
        self.storage_file = f'{self.folder.name}_0.mcap'
        self._topics: Dict[str, _Topic] = {}
        self._schemas: Dict[str, int] = {}
        self._first_ns: Optional[int] = None
        self._last_ns: Optional[int] = None
        self.closed = False
        self._file = open(self.folder / self.storage_file, 'wb')
        self._writer = Writer(self._file, compression=CompressionType.ZSTD)
        self._writer.start(profile='ros2', library='footpad_robot recorder (rosbag2_storage_mcap conventions)')

    def add_topic(self, name: str, type_name: str, schema_text: str, offered_qos_profiles: Sequence[dict] = (),
                  type_description_hash: str = ''):
        """A topic and its type ('pkg/msg/Type'), with the ros2msg schema text and what its publishers offer."""
        if name in self._topics:
            return
        if type_name not in self._schemas:
            self._schemas[type_name] = self._writer.register_schema(
                name=type_name, encoding='ros2msg', data=schema_text.encode())
        profiles = list(offered_qos_profiles)
        channel_id = self._writer.register_channel(
            topic=name, message_encoding=SERIALIZATION_FORMAT, schema_id=self._schemas[type_name],
            metadata={'offered_qos_profiles': qos_profiles_text(profiles), 'topic_type_hash': type_description_hash})
        self._topics[name] = _Topic(name, type_name, channel_id, profiles, type_description_hash)

    def has_topic(self, name: str) -> bool:
        return name in self._topics

    def write(self, topic: str, data: bytes, received_ns: int, sent_ns: Optional[int] = None):
        """One serialized (CDR) message of a topic added before."""
        entry = self._topics[topic]
        self._writer.add_message(channel_id=entry.channel_id, log_time=received_ns, data=data,
                                 publish_time=received_ns if sent_ns is None else sent_ns,
                                 sequence=entry.message_count)
        entry.message_count += 1
        self._first_ns = received_ns if self._first_ns is None else min(self._first_ns, received_ns)
        self._last_ns = received_ns if self._last_ns is None else max(self._last_ns, received_ns)

    @property
    def message_count(self) -> int:
        return sum(topic.message_count for topic in self._topics.values())

    def metadata(self) -> dict:
        """The bag's metadata (rosbag2_storage::BagMetadata, version 9) as written under rosbag2_bagfile_information."""
        start = self._first_ns or 0
        duration = (self._last_ns - start) if self._last_ns is not None else 0
        return {
            'version': METADATA_VERSION,
            'storage_identifier': STORAGE_ID,
            'duration': {'nanoseconds': duration},
            'starting_time': {'nanoseconds_since_epoch': start},
            'message_count': self.message_count,
            'topics_with_message_count': [
                {'topic_metadata': {'name': t.name, 'type': t.type_name, 'serialization_format': SERIALIZATION_FORMAT,
                                    'offered_qos_profiles': t.offered_qos_profiles,
                                    'type_description_hash': t.type_description_hash},
                 'message_count': t.message_count}
                for t in self._topics.values()],
            'compression_format': '',
            'compression_mode': '',
            'relative_file_paths': [self.storage_file],
            'files': [{'path': self.storage_file, 'starting_time': {'nanoseconds_since_epoch': start},
                       'duration': {'nanoseconds': duration}, 'message_count': self.message_count}],
            'custom_data': {},
            'ros_distro': ROS_DISTRO,
        }

    def close(self):
        """The metadata record, the MCAP summary, then metadata.yaml; a second call does nothing."""
        if self.closed:
            return
        self.closed = True
        metadata = self.metadata()
        self._writer.add_metadata('rosbag2', {'serialized_metadata': yaml.safe_dump(metadata, sort_keys=False)})
        self._writer.finish()
        self._file.close()
        (self.folder / METADATA_FILE).write_text(
            yaml.safe_dump({'rosbag2_bagfile_information': metadata}, sort_keys=False))


def storage_files(path) -> List[Path]:
    """The MCAP files of a recording: a bag folder's (from its metadata.yaml), or the one MCAP file named."""
    path = Path(path).expanduser()
    if not path.is_dir():
        return [path]
    metadata_path = path / METADATA_FILE
    if not metadata_path.exists():
        found = sorted(path.glob('*.mcap'))
        if not found:
            raise InputFileError(f'{path}: a directory with no {METADATA_FILE} and no .mcap file: neither a rosbag2 '
                                 'bag nor an MCAP recording')
        return found
    document = load_yaml_mapping(metadata_path, 'rosbag2 metadata file')
    with schema_errors(metadata_path, 'rosbag2 metadata file'):
        information = document['rosbag2_bagfile_information']
        if information['storage_identifier'] != STORAGE_ID:
            raise InputFileError(f'{metadata_path}: storage {information["storage_identifier"]!r}; '
                                 f'only {STORAGE_ID!r} bags are read here')
        names = [str(name) for name in information['relative_file_paths']]
    files = [path / Path(name).name for name in names]
    missing = [str(f) for f in files if not f.is_file()]
    if missing:
        raise InputFileError(f'{metadata_path}: names {", ".join(missing)}, which is missing')
    return files
