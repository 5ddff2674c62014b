"""Declaring a node's parameters: descriptors in code, default values in the node's file in config/.

Each node lists ParameterSpec entries (type, description, constraints). The values come from
config/<node>.yaml, the same ROS parameter file users pass with `--ros-args --params-file`, so that file is
the one place where defaults live. A spec without a value in that file, or a value in the file that no spec
declares, is an error at start-up (and in the tests), so the two cannot drift apart.
"""
from dataclasses import dataclass
from typing import Any, Iterable, Optional, Sequence

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.parameter import Parameter

from footpad_robot.bounded_files import InputFileError, load_yaml_mapping, schema_errors
from footpad_robot.paths import config_path
from footpad_robot.realtime_priority import PRIORITY_RANGE

_TYPES = {
    'bool': Parameter.Type.BOOL,
    'int': Parameter.Type.INTEGER,
    'double': Parameter.Type.DOUBLE,
    'string': Parameter.Type.STRING,
    'string[]': Parameter.Type.STRING_ARRAY,
    'double[]': Parameter.Type.DOUBLE_ARRAY,
    'int[]': Parameter.Type.INTEGER_ARRAY,
}


@dataclass(frozen=True)
class ParameterSpec:
    name: str
    type: str  # a key of _TYPES
    description: str
    read_only: bool = False
    range: Optional[Sequence[float]] = None  # (low, high), inclusive, for int and double
    choices: Optional[Sequence[str]] = None  # allowed values of a string parameter

    def descriptor(self) -> ParameterDescriptor:
        text = self.description
        if self.choices:
            text += f" (one of: {', '.join(self.choices)})"
        descriptor = ParameterDescriptor(
            name=self.name, type=_TYPES[self.type].value, description=text, read_only=self.read_only)
        if self.range is not None and self.type == 'double':
            descriptor.floating_point_range = [
                FloatingPointRange(from_value=float(self.range[0]), to_value=float(self.range[1]))]
        if self.range is not None and self.type == 'int':
            descriptor.integer_range = [IntegerRange(from_value=int(self.range[0]), to_value=int(self.range[1]))]
        return descriptor

    def check(self, value: Any) -> Optional[str]:
        """Why value is refused for this parameter, or None. (ROS checks types and ranges; this adds choices.)"""
        if self.choices and value not in self.choices:
            return f'{self.name}={value!r} refused: must be one of {", ".join(self.choices)}'
        return None


# Shared by the camera loop's nodes (sim_node, camera_emulator, pose_tracker, mocap_tracker):
# footpad_robot.realtime_priority.
REALTIME_PRIORITY_PARAMETER = ParameterSpec(
    'realtime_priority', 'int', "SCHED_FIFO priority of all the node's threads (1-98; 0: normal scheduling); "
    'where not permitted, a warning and normal scheduling', read_only=True, range=PRIORITY_RANGE)


def node_defaults(node_name: str, path=None) -> dict:
    """The ros__parameters of node_name in its parameter file (config/<node_name>.yaml by default)."""
    path = path or config_path(node_name + '.yaml')
    document = load_yaml_mapping(path, 'ROS parameter file')
    with schema_errors(path, 'ROS parameter file'):
        for key, section in document.items():
            # Keys are node names, possibly with a namespace pattern in front: sim_node, /**/sim_node.
            if str(key).rsplit('/', 1)[-1] == node_name:
                return dict((section or {}).get('ros__parameters', {}))
    raise InputFileError(f'{path}: not a ROS parameter file for {node_name}: it has no section {node_name}:')


def declare_parameters(node, specs: Iterable[ParameterSpec], defaults_node: Optional[str] = None) -> dict:
    """Declare specs on node with defaults from its config file; return {name: value} as ROS resolved it.

    Values given on the command line or in a --params-file override the defaults, as usual in ROS. A value
    that fails a spec's own check (choices) raises ValueError with the reason, so the node refuses to start.
    """
    specs = list(specs)
    defaults = node_defaults(defaults_node or node.get_name())
    names = {spec.name for spec in specs}
    undeclared = sorted(set(defaults) - names)
    if undeclared:
        raise ValueError(f'config/{defaults_node or node.get_name()}.yaml names undeclared parameters: {undeclared}')
    _widen_integer_overrides(node, specs)
    values = {}
    for spec in specs:
        if spec.name not in defaults:
            raise ValueError(f'config/{defaults_node or node.get_name()}.yaml has no default for {spec.name!r}')
        default = defaults[spec.name]
        if default == [] or default is None:
            # An empty list carries no type; declare by type so the parameter still has the right one.
            parameter = node.declare_parameter(spec.name, _TYPES[spec.type], spec.descriptor())
            value = parameter.value if parameter.value is not None else []
        else:
            if spec.type == 'double' and isinstance(default, int) and not isinstance(default, bool):
                default = float(default)
            if spec.type == 'double[]':
                default = [float(v) for v in default]
            value = node.declare_parameter(spec.name, default, spec.descriptor()).value
        problem = spec.check(value)
        if problem:
            raise ValueError(problem)
        values[spec.name] = value
    return values


def _widen_integer_overrides(node, specs):
    """Let `-p dwell_s:=5` set a double parameter: ROS types that value INTEGER and would refuse it."""
    overrides = node._parameter_overrides  # rclpy keeps --ros-args/--params-file values here until declared
    for spec in specs:
        override = overrides.get(spec.name)
        if override is None:
            continue
        if spec.type == 'double' and override.type_ == Parameter.Type.INTEGER:
            overrides[spec.name] = Parameter(spec.name, Parameter.Type.DOUBLE, float(override.value))
        elif spec.type == 'double[]' and override.type_ == Parameter.Type.INTEGER_ARRAY:
            overrides[spec.name] = Parameter(spec.name, Parameter.Type.DOUBLE_ARRAY, [float(v) for v in override.value])


def refuse_unless_valid(specs: Iterable[ParameterSpec]):
    """An on-set-parameters callback applying the specs' own checks; ROS applies types, ranges, read-only."""
    from rcl_interfaces.msg import SetParametersResult

    by_name = {spec.name: spec for spec in specs}

    def callback(parameters):
        for parameter in parameters:
            spec = by_name.get(parameter.name)
            problem = spec.check(parameter.value) if spec else None
            if problem:
                return SetParametersResult(successful=False, reason=problem)
        return SetParametersResult(successful=True)

    return callback
