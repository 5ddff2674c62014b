"""ROS 2 message definitions as MCAP's `ros2msg` schema text, read from the installed .msg files.

An MCAP file that Foxglove (or mcap_ros2's reader) can decode carries, per message type, the type's .msg
text followed by the text of every type it uses, each after a separator line and `MSG: pkg/Type`. The .msg
files are installed under <prefix>/share/<pkg>/msg/, found through the ament index. An action's topics carry
messages rosidl generates from <prefix>/share/<pkg>/action/<Name>.action: its feedback topic
`<Name>_FeedbackMessage` (the goal's id and the .action file's feedback section), whose text is built here.
"""
import re
from functools import lru_cache
from pathlib import Path

PRIMITIVES = {
    'bool', 'byte', 'char', 'float32', 'float64', 'int8', 'uint8', 'int16', 'uint16', 'int32', 'uint32',
    'int64', 'uint64', 'string', 'wstring',
}
SEPARATOR = '=' * 80
ACTION_SECTIONS = ('Goal', 'Result', 'Feedback')  # the parts of a .action file, in order, between `---` lines


def _package_share(package: str) -> Path:
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory(package))


@lru_cache(maxsize=None)
def message_text(type_name: str) -> str:
    """The .msg text of 'pkg/msg/Type' (or 'pkg/Type'), or of a message generated from an action
    ('pkg/action/Name_Feedback', 'pkg/action/Name_FeedbackMessage', ...)."""
    package, kind, name = _split(type_name)
    if kind == 'action':
        return _action_message_text(package, name)
    return (_package_share(package) / 'msg' / f'{name}.msg').read_text()


def _action_message_text(package: str, name: str) -> str:
    action, _, part = name.rpartition('_')
    if part == 'FeedbackMessage':  # what the action's feedback topic carries (rosidl's action wrapper)
        return f'unique_identifier_msgs/UUID goal_id\n{package}/action/{action}_Feedback feedback\n'
    if not action or part not in ACTION_SECTIONS:
        raise ValueError(f'{package}/action/{name}: no message of this name is generated from an action')
    path = _package_share(package) / 'action' / f'{action}.action'
    sections = re.split(r'^---[ \t]*$', path.read_text(), flags=re.MULTILINE)
    if len(sections) != len(ACTION_SECTIONS):
        raise ValueError(f'{path}: {len(sections)} sections where an action has {len(ACTION_SECTIONS)}')
    return sections[ACTION_SECTIONS.index(part)].strip('\n') + '\n'


def _split(type_name: str):
    parts = type_name.split('/')
    if len(parts) == 3:
        return parts[0], parts[1], parts[2]
    if len(parts) == 2:
        return parts[0], 'msg', parts[1]
    raise ValueError(f'not a message type name: {type_name!r}')


def field_types(text: str, package: str):
    """The non-primitive types ('pkg/Type') that the fields of a .msg text use, in order of appearance."""
    used = []
    for line in text.splitlines():
        line = line.split('#', 1)[0].strip()
        if not line:
            continue
        # Constants have primitive types too, so the type token alone decides.
        base = re.sub(r'\[.*\]$', '', line.split()[0])
        base = re.sub(r'<=\d+$', '', base)
        if base in PRIMITIVES:
            continue
        used.append(base if '/' in base else f'{package}/{base}')
    return used


def schema_text(type_name: str) -> str:
    """The ros2msg schema of type_name: its .msg text, then every type it depends on."""
    package, _, name = _split(type_name)
    top = message_text(type_name)
    sections, seen, pending = [], {f'{package}/{name}'}, list(field_types(top, package))
    while pending:
        dependency = pending.pop(0)
        if dependency in seen:
            continue
        seen.add(dependency)
        text = message_text(dependency)
        sections.append(f'{SEPARATOR}\nMSG: {dependency}\n{text}')
        pending.extend(field_types(text, dependency.split('/')[0]))
    return '\n'.join([top.rstrip('\n')] + [section.rstrip('\n') for section in sections]) + '\n'
