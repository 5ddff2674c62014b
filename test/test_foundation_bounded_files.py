"""footpad_robot.bounded_files: only regular files are read, never more than the limit, errors name the file;
and every loader of the project reads through it (issue 15: `calibration_file:=/dev/zero` ate 24 GB)."""
import contextlib
import copy
import os
import resource
import signal
import threading

import pytest
import yaml
from hypothesis import strategies as st

from conftest import REPO

from footpad_robot.bounded_files import (InputFileError, load_yaml, load_yaml_mapping, read_bytes, read_text,
                                         regular_file, schema_errors)

LIMIT = 1000


@pytest.fixture
def fifo(tmp_path):
    path = tmp_path / 'pipe.yaml'
    os.mkfifo(path)
    return path


def refused(path, **kwargs) -> str:
    with pytest.raises(InputFileError) as caught:
        read_bytes(path, **kwargs)
    assert str(caught.value).startswith(str(path)), 'the message starts with the file name'
    return str(caught.value)


def test_a_regular_file_is_read_whole_up_to_the_limit(tmp_path):
    path = tmp_path / 'ok.yaml'
    path.write_bytes(b'x' * LIMIT)
    assert read_bytes(path, max_bytes=LIMIT) == b'x' * LIMIT
    path.write_bytes(b'x' * (LIMIT + 1))
    assert 'is more than a file may have' in refused(path, max_bytes=LIMIT)


def test_devices_directories_and_fifos_are_refused_without_reading(tmp_path, fifo):
    assert 'a character device' in refused('/dev/zero')
    assert 'a directory' in refused(tmp_path)
    assert 'a FIFO' in refused(fifo)  # no writer: a plain open() would block here forever


def test_a_fifo_with_a_writer_is_refused_too(fifo):
    # The writer blocks in open() until a reader opens the FIFO; the check must not be that reader.
    writer = threading.Thread(target=lambda: open(fifo, 'wb').close(), daemon=True)
    writer.start()
    assert 'a FIFO' in refused(fifo)
    open(fifo, 'rb').close()  # let the writer go
    writer.join(timeout=5)


def test_a_large_sparse_file_is_refused_by_its_size(tmp_path):
    path = tmp_path / 'big.yaml'
    with open(path, 'wb') as handle:
        handle.truncate(100 * 1024 * 1024)
    assert '100.0 MiB is more than' in refused(path)


def test_a_file_reporting_no_size_is_still_bounded(tmp_path):
    # /proc files report size 0 and may be longer than it: the read itself stops past the limit.
    assert os.stat('/proc/self/maps').st_size == 0
    assert 'is more than' in refused('/proc/self/maps', max_bytes=10)


def test_symbolic_links_are_followed_to_what_they_name(tmp_path):
    target = tmp_path / 'table.yaml'
    target.write_text('a: 1\n')
    (tmp_path / 'good').symlink_to(target)
    (tmp_path / 'zero').symlink_to('/dev/zero')
    assert load_yaml(tmp_path / 'good') == {'a': 1}
    assert 'a character device' in refused(tmp_path / 'zero')


def test_missing_and_empty_names(tmp_path):
    assert 'No such file' in refused(tmp_path / 'missing.yaml')
    with pytest.raises(InputFileError, match='empty file name'):
        read_bytes('')
    with pytest.raises(InputFileError, match='empty file name'):
        regular_file(None, 'calibration table')


def test_text_must_be_utf8(tmp_path):
    path = tmp_path / 'binary.yaml'
    path.write_bytes(b'abc\xff\xfe')
    with pytest.raises(InputFileError, match=r'binary.yaml: not a sensor file: not UTF-8 text \(byte 3'):
        read_text(path, what='sensor file')


def test_yaml_errors_name_the_file_and_aliases_are_refused(tmp_path):
    path = tmp_path / 'bad.yaml'
    path.write_text('a: [1, 2\n')
    with pytest.raises(InputFileError, match='bad.yaml: not a path file: not valid YAML'):
        load_yaml(path, 'path file')
    bomb = 'a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n' + ''.join(
        f'{chr(98 + k)}: &{chr(98 + k)} [{", ".join(["*" + chr(97 + k)] * 10)}]\n' for k in range(8))
    assert yaml.safe_load(bomb)['i'][0][0][0][0][0][0][0][0] == [1] * 10  # 10^9 elements for a walker
    path.write_text(bomb)
    with pytest.raises(InputFileError, match=r'YAML aliases \(\*name\) are refused'):
        load_yaml(path)
    path.write_text('a: &loop [1, *loop]\n')
    with pytest.raises(InputFileError, match='aliases'):
        load_yaml(path)
    path.write_text('a: &five 5\nb: *five\n')
    assert load_yaml(path) == {'a': 5, 'b': 5}, 'an alias of a scalar expands to nothing larger'
    path.write_text('[' * 100000)
    with pytest.raises(InputFileError, match='bad.yaml: not a YAML file'):
        load_yaml(path)


def test_a_mapping_is_required_where_one_is_expected(tmp_path):
    path = tmp_path / 'list.yaml'
    path.write_text('- 1\n- 2\n')
    with pytest.raises(InputFileError, match='list.yaml: not a world file: expected a mapping of keys, found a '
                                             'YAML list'):
        load_yaml_mapping(path, 'world file')
    path.write_text('')
    with pytest.raises(InputFileError, match='found an empty file'):
        load_yaml_mapping(path, 'world file')


def test_schema_errors_become_input_file_errors(tmp_path):
    with pytest.raises(InputFileError, match=r"x.yaml: not a sensor file: missing key 'gases'"):
        with schema_errors('x.yaml', 'sensor file'):
            {}['gases']
    with pytest.raises(InputFileError, match='x.yaml: not a sensor file: string indices must be integers'):
        with schema_errors('x.yaml', 'sensor file'):
            text = 'text'
            text['a']


# --- every loader of the project reads through it (issue 15, finding 4) -------------------------------------
# Each entry: what the loader reads, the loader (module, function; looked up when the test runs), a valid file.
LOADERS = {
    'ROS parameter file': ('footpad_robot.parameters', 'node_defaults', 'controller_node.yaml'),
    'calibration table': ('robot_control.calibration_table', 'load_table', 'calibration/tethered_paper_160.yaml'),
    'path file': ('robot_control.path_files', 'load_path_file', 'paths/square_150mm.yaml'),
    'route file': ('robot_control.path_files', 'load_route', 'routes/gas_leak_grid.yaml'),
    'sensor file': ('robot_driver.gas.sensor_model', 'load_sensor_config', 'gas/mics5524.yaml'),
    'world file': ('robot_sim.plume', 'load_world', 'worlds/gas_leak.yaml'),
    'gas world file': ('robot_sim.gas_world', 'load_world', 'worlds/gas_leak_filaments.yaml'),
    'robot preset': ('robot_sim.presets', 'load_robot', 'robots/tethered.yaml'),
    'substrate preset': ('robot_sim.presets', 'load_substrate', 'substrates/paper.yaml'),
    'targets file': ('robot_sim.fit_model', 'load_targets', 'targets/table_s4.yaml'),
    'DLTdv8 xypts file': ('robot_control.dltdv8', 'read_xypts', None),
    'MCAP recording': ('footpad_robot.run_report', 'read_run', None),
    'camera calibration file': ('robot_driver.pose.camera_model', 'load_camera', 'camera/emulated_overhead.yaml'),
    'marker file': ('robot_driver.pose.markers', 'load_marker_spec', 'markers/fiducial_10mm.yaml'),
}
YAML_LOADERS = [name for name, (_, _, sample) in LOADERS.items() if sample]
MEMORY_HEADROOM = 1 << 30  # a loader that reads without limit hits this instead of the machine's memory
HANG_S = 5.0               # ... and one that blocks is interrupted after this long


def loader(kind):
    import importlib

    module, function, _ = LOADERS[kind]
    load = getattr(importlib.import_module(module), function)
    return (lambda path: load('controller_node', path)) if kind == 'ROS parameter file' else load


@contextlib.contextmanager
def guarded():
    """Bounded memory and time for a loader under test, so a regression fails the test, not the machine."""
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    with open('/proc/self/statm') as handle:
        used = int(handle.read().split()[0]) * resource.getpagesize()
    resource.setrlimit(resource.RLIMIT_AS, (used + MEMORY_HEADROOM, hard))

    def hung(*_):
        raise TimeoutError(f'the loader blocked for {HANG_S} s')

    previous = signal.signal(signal.SIGALRM, hung)
    signal.setitimer(signal.ITIMER_REAL, HANG_S)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))


def refused_by(kind, path) -> str:
    load = loader(kind)
    with pytest.raises(ValueError) as caught, guarded():  # InputFileError, or a loader's own ValueError
        load(path)
    assert str(path) in str(caught.value), f'the message names the file: {caught.value}'
    assert len(str(caught.value)) < 600, 'one clear line'
    return str(caught.value)


@pytest.fixture(scope='module')
def bad_inputs(tmp_path_factory):
    folder = tmp_path_factory.mktemp('bad_inputs')
    fifo = folder / 'pipe.yaml'
    os.mkfifo(fifo)
    large = folder / 'large.yaml'
    with open(large, 'wb') as handle:
        handle.truncate(100 * 1024 * 1024)
    return {'/dev/zero': '/dev/zero', 'a directory': folder, 'a FIFO': fifo, 'a 100 MB file': large}


@pytest.mark.parametrize('kind', LOADERS)
@pytest.mark.parametrize('bad', ['/dev/zero', 'a directory', 'a FIFO', 'a 100 MB file'])
def test_every_loader_refuses_devices_directories_fifos_and_huge_files(bad_inputs, kind, bad):
    message = refused_by(kind, bad_inputs[bad])
    expected = {'/dev/zero': 'a character device', 'a directory': 'a directory', 'a FIFO': 'a FIFO',
                'a 100 MB file': '100.0 MiB is more than'}[bad]
    if kind == 'MCAP recording' and bad == 'a 100 MB file':
        expected = 'not a readable MCAP recording'  # recordings are streamed, any size: its content is refused
    assert expected in message and kind in message, message


@pytest.mark.parametrize('kind', LOADERS)
def test_every_loader_refuses_a_file_of_another_kind_with_a_clear_error(tmp_path, kind):
    other = REPO / 'config' / ('paths/straight.yaml' if kind.endswith('preset') else 'robots/tethered.yaml')
    refused_by(kind, other)
    for name, content in (('list.yaml', b'- 1\n- 2\n'), ('binary.yaml', bytes(range(256))), ('empty.yaml', b''),
                          ('text.yaml', b'just some words\n')):
        (tmp_path / name).write_bytes(content)
        refused_by(kind, tmp_path / name)


JUNK = st.recursive(st.none() | st.booleans() | st.integers(-10 ** 30, 10 ** 30) | st.floats() | st.text(max_size=8),
                    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=6), inner, max_size=4),
                    max_leaves=12)


def _locations(document, prefix=()):
    """Every key path in a YAML document, e.g. ('gases', 'ethanol', 'a')."""
    items = document.items() if isinstance(document, dict) else enumerate(document) if isinstance(document, list) else ()
    for key, value in items:
        yield prefix + (key,)
        yield from _locations(value, prefix + (key,))


@pytest.mark.parametrize('kind', YAML_LOADERS)
def test_a_valid_file_with_any_value_replaced_loads_or_is_refused_clearly(tmp_path, kind):
    from hypothesis import HealthCheck, given, settings

    sample = yaml.safe_load((REPO / 'config' / LOADERS[kind][2]).read_text())
    if kind == 'calibration table':  # 6 of its 357 points (with their residuals): as valid, 50 times faster
        sample['points'] = sample['points'][:6]
        sample['fit']['residuals'] = {key: values[:6] for key, values in sample['fit']['residuals'].items()}
    locations = sorted(_locations(sample), key=str)
    (tmp_path / 'valid.yaml').write_text(yaml.dump(sample, Dumper=yaml.CSafeDumper))
    assert loader(kind)(tmp_path / 'valid.yaml') is not None

    @settings(max_examples=25, deadline=None, suppress_health_check=list(HealthCheck), database=None)
    @given(location=st.sampled_from(locations), junk=JUNK)
    def check(location, junk):
        document = copy.deepcopy(sample)
        parent = document
        for key in location[:-1]:
            parent = parent[key]
        if kind == 'calibration table' and location == ('fit',):
            junk = junk if junk is not None else 'no fit'  # None asks for a refit: valid, and seconds long
        parent[location[-1]] = junk
        path = tmp_path / 'mutated.yaml'
        path.write_text(yaml.dump(document, Dumper=yaml.CSafeDumper))
        try:
            with guarded():
                loader(kind)(path)
        except ValueError as error:  # InputFileError, or a loader's own ValueError naming the file
            assert str(path) in str(error), error

    check()
