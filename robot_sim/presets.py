"""Robot and substrate presets: plain YAML dicts in config/robots and config/substrates, by name or path.

A preset may start from another: `inherits: <name or path>` takes every field of that preset (resolved the same
way, in the same folder), and the file's own fields replace them. A variant of a fitted robot (another sample of
Table S2, a payload) thus follows every refit of its base.
"""
import dataclasses
from pathlib import Path

import math

import numpy as np

from footpad_robot.bounded_files import InputFileError, load_yaml_mapping, schema_errors
from footpad_robot.paths import resolve_config_file
from robot_sim.dynamics import RobotParams, SubstrateParams, params_row


def _values(name_or_path, folder, seen=()):
    """The preset's fields, with those of the preset it inherits from underneath."""
    path = resolve_config_file(str(name_or_path), folder)
    what = f'{folder[:-1]} preset'  # 'robot preset', 'substrate preset'
    if path in seen:
        raise InputFileError(f'{path}: not a {what}: it inherits from itself')
    values = load_yaml_mapping(path, what)
    base = values.pop('inherits', None)
    if base is None:
        return path, values
    _, inherited = _values(base, folder, seen + (path,))
    return path, {**inherited, **values}


def _load(cls, name_or_path, folder):
    path, values = _values(name_or_path, folder)
    what = f'{folder[:-1]} preset'
    fields = {field.name for field in dataclasses.fields(cls)}
    unknown = sorted(set(values) - fields, key=str)
    missing = sorted(fields - set(values))
    if unknown or missing:
        raise InputFileError(f'{path}: not a {what}: unknown keys {unknown}, missing keys {missing}')
    with schema_errors(path, what):
        numbers = {key: float(value) for key, value in values.items()}
        bad = sorted(key for key, value in numbers.items() if not math.isfinite(value))
        if bad:
            raise ValueError(f'{", ".join(bad)} not finite')
        return cls(**numbers)


def load_robot(name_or_path) -> RobotParams:
    """A robot preset: 'tethered', 'untethered', or a path to a YAML file with RobotParams' fields."""
    if isinstance(name_or_path, RobotParams):
        return name_or_path
    return _load(RobotParams, name_or_path, 'robots')


def load_substrate(name_or_path) -> SubstrateParams:
    """A substrate preset: 'paper', 'polymer', 'metal', or a path to a YAML file with SubstrateParams' fields."""
    if isinstance(name_or_path, SubstrateParams):
        return name_or_path
    return _load(SubstrateParams, name_or_path, 'substrates')


def load_params_row(robot, substrate) -> np.ndarray:
    """The integrator's parameter vector for a robot preset on a substrate preset (names, paths or objects)."""
    return params_row(load_robot(robot), load_substrate(substrate))


def write_preset(preset, path, header: str = '') -> Path:
    """Write a RobotParams or SubstrateParams as a preset file (e.g. a fitted one) that the loaders read back."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    lines = [f'# {line}' for line in header.splitlines()]
    lines += [f'{field.name}: {getattr(preset, field.name)!r}' for field in dataclasses.fields(preset)]
    path.write_text('\n'.join(lines) + '\n')
    return path
