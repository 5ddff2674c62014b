"""Running one node as a process: --help, clean exit 0 on SIGINT and SIGTERM, a safe-state hook before teardown.

rclpy's own signal handlers shut the context down at once, which leaves a node no chance to publish its
last words (the driver must publish `enable=false` and switch its device off). So the runner takes SIGINT
and SIGTERM itself, stops spinning, calls the node's on_shutdown() while ROS still works, then tears down.
Every node it runs says when its use_sim_time clock waits for /clock (footpad_robot.clock_wait).

`<node> --help` (before any --ros-args) prints what the node's module says about itself: the first paragraph
of its docstring and its PARAMETERS with their descriptions, types, ranges and defaults, then exits 0 without
starting ROS. A node that cannot start because of what it was given (a parameter value out of range or
refused, a file it cannot use, a bad name) logs one FATAL line saying so, without a traceback, and the
process exits 1; anything else that goes wrong still prints its traceback.
"""
import json
import re
import signal
import sys
import threading
import traceback

import rclpy
from rclpy.exceptions import NameValidationException, ParameterException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.signals import SignalHandlerOptions

from footpad_robot.clock_wait import watch_clock

SPIN_PERIOD_S = 0.05  # how often the loop looks at the stop flag: bounds the reaction time to a signal
HELP_FLAGS = ('-h', '--help')
# What a user's input can cause while a node is built: reported in one line, as a refusal, not as a crash.
CONFIGURATION_ERRORS = (ParameterException, NameValidationException, ValueError, OSError)


def _node_module(node_factory):
    return sys.modules.get(getattr(node_factory, '__module__', None) or '')


def node_name_of(node_factory, argv) -> str:
    """The node's name as its module's docstring starts ('controller_node: ...'), else the executable's."""
    doc = getattr(_node_module(node_factory), '__doc__', None) or ''
    match = re.match(r'\s*([A-Za-z_][A-Za-z0-9_]*):', doc)
    if match:
        return match.group(1)
    return (argv[0].rsplit('/', 1)[-1] if argv else '') or 'node'


def wants_help(argv) -> bool:
    """--help or -h among the arguments before --ros-args (after it, the arguments are ROS's)."""
    own = list(argv[1:])
    if '--ros-args' in own:
        own = own[:own.index('--ros-args')]
    return any(flag in own for flag in HELP_FLAGS)


def help_text(node_factory, argv) -> str:
    """The node's --help: what it is, how to run it, its parameters with descriptions and defaults."""
    from footpad_robot.parameters import node_defaults

    module = _node_module(node_factory)
    name = node_name_of(node_factory, argv)
    summary = (getattr(module, '__doc__', None) or '').strip().split('\n\n')[0]
    lines = [summary, '', f'usage: ros2 run footpad_robot {name} [--help] [--ros-args [-p NAME:=VALUE]... '
             '[--params-file FILE] [-r __ns:=/NAMESPACE]]', '']
    specs = list(getattr(module, 'PARAMETERS', None) or [])
    if not specs:
        return '\n'.join(lines + ['This node has no parameters.'])
    try:
        defaults, where = node_defaults(name), f'config/{name}.yaml'
    except ValueError as error:
        defaults, where = {}, f'none found: {error}'
    lines.append(f'parameters (defaults from {where}; set with -p NAME:=VALUE):')
    for spec in specs:
        facts = [spec.type]
        if spec.name in defaults:
            facts.append(f'default {json.dumps(defaults[spec.name])}')  # true, 0.5, "paper", [] as in YAML
        if spec.range is not None:
            facts.append(f'{spec.range[0]:g}..{spec.range[1]:g}')
        if spec.read_only:
            facts.append('read-only, set at start')
        lines.append(f'  {spec.name} ({", ".join(facts)})')
        lines.append(f'      {spec.descriptor().description}')
    return '\n'.join(lines)


def _refusal(name, error) -> str:
    text = ' '.join(str(error).split())
    # rclpy's ParameterException reads '<message>: <parameter name>'; its message may end 'Reason: <why>'.
    parameter = re.fullmatch(r'(.*): ([A-Za-z_][A-Za-z0-9_.]*)', text) if isinstance(error, ParameterException) else None
    if parameter:
        text = f'parameter {parameter.group(2)!r} refused: {parameter.group(1).split("Reason: ", 1)[-1]}'
    return f'{name} cannot start: {text} (`{name} --help` lists its parameters, their ranges and defaults)'


def run_node(node_factory, args=None) -> int:
    """Create the node with node_factory(), spin it until a signal, and return the process exit code."""
    argv = sys.argv if args is None else args
    name = node_name_of(node_factory, argv)
    if wants_help(argv):
        print(help_text(node_factory, argv))
        return 0
    try:
        rclpy.init(args=argv, signal_handler_options=SignalHandlerOptions.NO)
    except Exception as error:  # rcl's parser of --ros-args: the message says what it could not read
        print(f'[FATAL] {name}: bad ROS arguments: {" ".join(str(error).split())}', file=sys.stderr)
        return 2
    stop = threading.Event()
    previous = {sig: signal.signal(sig, lambda *_: stop.set()) for sig in (signal.SIGINT, signal.SIGTERM)}
    node = None
    exit_code = 0
    try:
        node = node_factory()
        watch_clock(node)
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        while not stop.is_set() and rclpy.ok() and getattr(node, 'finished_exit_code', None) is None:
            executor.spin_once(timeout_sec=SPIN_PERIOD_S)
        exit_code = getattr(node, 'finished_exit_code', None) or 0
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except CONFIGURATION_ERRORS as error:
        exit_code = 1
        if node is None:  # refused while it was being built: the user's input, not a crash
            rclpy.logging.get_logger(name).fatal(_refusal(name, error))
        else:
            node.get_logger().fatal(f'{type(error).__name__}: {error}')
            traceback.print_exc()
    except Exception as error:  # the node failed: report, then still go to the safe state below
        exit_code = 1
        message = f'{type(error).__name__}: {error}'
        if node is not None:
            node.get_logger().fatal(message)
        else:
            print(f'[FATAL] {name} could not start: {message}', file=sys.stderr)
        traceback.print_exc()
    finally:
        if node is not None:
            hook = getattr(node, 'on_shutdown', None)
            if hook is not None:
                try:
                    hook()
                except Exception:
                    exit_code = 1
                    traceback.print_exc()
            node.destroy_node()
        rclpy.try_shutdown()
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    return exit_code
