"""Running one node, or several (footpad_robot.fleet_host), as a process: --help, clean exit 0 on SIGINT and
SIGTERM, a safe-state hook before teardown.

rclpy's own signal handlers shut the context down at once, which leaves a node no chance to publish its
last words (the driver must publish `enable=false` and switch its device off). So the runner takes SIGINT
and SIGTERM itself, stops spinning, calls the node's on_shutdown() while ROS still works, then tears down.
Several nodes in one process share one context (one DDS participant) and one executor; their on_shutdown()
hooks run in the order the nodes were built.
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
from rclpy.executors import Executor, ExternalShutdownException, SingleThreadedExecutor
from rclpy.signals import SignalHandlerOptions
from rclpy.task import Future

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


def _refusal(name, error, node_label=None) -> str:
    text = ' '.join(str(error).split())
    # rclpy's ParameterException reads '<message>: <parameter name>'; its message may end 'Reason: <why>'.
    parameter = re.fullmatch(r'(.*): ([A-Za-z_][A-Za-z0-9_.]*)', text) if isinstance(error, ParameterException) else None
    if parameter:
        text = f'parameter {parameter.group(2)!r} refused: {parameter.group(1).split("Reason: ", 1)[-1]}'
    where = f'{node_label}: ' if node_label not in (None, name) else ''  # which of a host's nodes
    kind = (node_label or name).rsplit('/', 1)[-1]
    return f'{name} cannot start: {where}{text} (`{kind} --help` lists its parameters, their ranges and defaults)'


def run_node(node_factory, args=None, executor_factory=SingleThreadedExecutor) -> int:
    """Create the node with node_factory(), spin it until a signal, and return the process exit code."""
    argv = sys.argv if args is None else args
    if wants_help(argv):
        print(help_text(node_factory, argv))
        return 0
    name = node_name_of(node_factory, argv)
    return run_nodes(name, [[(name, node_factory)]], argv, executor_factory)


def logger(nodes, name):
    """A lone node's own logger; a host's, named after the process, for what concerns all of its nodes."""
    return nodes[0].get_logger() if len(nodes) == 1 else rclpy.logging.get_logger(name)


def spin_a_while(executor, signalled) -> None:
    """Run the callbacks that come due within SPIN_PERIOD_S: all of them on rclpy's EventsExecutor (which
    spins until the future `signalled` is done, or the timeout), the first one on a wait-set executor."""
    if isinstance(executor, Executor):
        executor.spin_once(timeout_sec=SPIN_PERIOD_S)  # its spin_until_future_complete adds a callback per call
    else:
        executor.spin_until_future_complete(signalled, timeout_sec=SPIN_PERIOD_S)


def run_nodes(name, groups, argv, executor_factory=SingleThreadedExecutor) -> int:
    """Build the nodes of groups (lists of (label, factory) pairs; label names the node in messages) in one
    context, so one DDS participant, and spin them in one executor until a signal or until a node sets
    finished_exit_code; then call on_shutdown of every node of the first group, all at once (each in a thread
    of its own, so one node's wait for its last words to be acknowledged does not hold up the others), then
    of the next group, and so on; tear down and return the process exit code. A node that cannot be built
    stops the others the same way (exit 1)."""
    try:
        rclpy.init(args=argv, signal_handler_options=SignalHandlerOptions.NO)
    except Exception as error:  # rcl's parser of --ros-args: the message says what it could not read
        print(f'[FATAL] {name}: bad ROS arguments: {" ".join(str(error).split())}', file=sys.stderr)
        return 2
    stop = threading.Event()
    # Done once stopping: rclpy's EventsExecutor does not return at its spin timeout while callbacks keep coming
    # (20 driving robots in 4 hosts ignored SIGINT and SIGTERM until SIGKILL), but returns as soon as the future
    # it spins for is done. A thread completes it, not the signal handler: the handler runs between any two
    # bytecodes of the main thread, also inside the future's own locked methods, where it would wait forever.
    signalled = Future()

    def complete_when_stopping():
        stop.wait()
        signalled.set_result(True)

    threading.Thread(target=complete_when_stopping, name='signalled', daemon=True).start()
    previous = {sig: signal.signal(sig, lambda *_: stop.set()) for sig in (signal.SIGINT, signal.SIGTERM)}
    built = [[] for _ in groups]
    nodes = []
    executor = None
    label = name
    exit_code = 0

    def finished():
        return next((node.finished_exit_code for node in nodes
                     if getattr(node, 'finished_exit_code', None) is not None), None)

    try:
        for group, factories in zip(built, groups):
            for label, factory in factories:
                node = factory()
                group.append(node)
                nodes.append(node)
                watch_clock(node)
        executor = executor_factory()
        for node in nodes:
            executor.add_node(node)
        while not stop.is_set() and rclpy.ok() and finished() is None:
            spin_a_while(executor, signalled)
        exit_code = finished() or 0
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except CONFIGURATION_ERRORS as error:
        exit_code = 1
        if len(nodes) < sum(map(len, groups)):  # refused while being built: the user's input, not a crash
            rclpy.logging.get_logger(name).fatal(_refusal(name, error, label))
        else:
            logger(nodes, name).fatal(f'{type(error).__name__}: {error}')
            traceback.print_exc()
    except Exception as error:  # a node failed: report, then still go to the safe state below
        exit_code = 1
        message = f'{type(error).__name__}: {error}'
        if nodes:
            logger(nodes, name).fatal(message)
        else:
            print(f'[FATAL] {name} could not start: {message}', file=sys.stderr)
        traceback.print_exc()
    finally:
        stop.set()  # ends the thread that completes `signalled`
        if executor is not None:
            executor.shutdown()
        switch_off_now(nodes)
        for group in built:
            if not shut_down(group):
                exit_code = 1
        for node in nodes:
            node.destroy_node()
        rclpy.try_shutdown()
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    return exit_code


def switch_off_now(nodes) -> None:
    """Before any node's on_shutdown: every node with a switch_device_off_now() (a driver) tells its device and
    the simulator to switch off, one after the other in this thread without waiting for any reply, so in a host
    every robot's output is off within milliseconds, whatever its orderly shutdown costs after."""
    for node in nodes:
        hook = getattr(node, 'switch_device_off_now', None)
        if hook is not None:
            try:
                hook()
            except Exception:  # its on_shutdown still switches it off
                traceback.print_exc()
    if len(nodes) > 1 and any(hasattr(node, 'switch_device_off_now') for node in nodes):
        rclpy.logging.get_logger('fleet_host').info('every hosted driver told to switch off; shutting down')


def shut_down(nodes) -> bool:
    """Call every node's on_shutdown at once, one thread each (one alone in this thread); False if one failed."""
    hooks = [hook for hook in (getattr(node, 'on_shutdown', None) for node in nodes) if hook is not None]
    failed = []

    def call(hook):
        try:
            hook()
        except Exception:
            failed.append(hook)
            traceback.print_exc()

    if len(hooks) == 1:
        call(hooks[0])
        return not failed
    threads = [threading.Thread(target=call, args=(hook,), name='on_shutdown') for hook in hooks]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    return not failed
