"""fleet_host: many robots' nodes in one process, with one context (one DDS participant) and one executor.

    fleet_host --robots robot1,robot2,robot3 [--nodes driver_node,controller_node,gas_sensor_node] [--ros-args ...]

For each robot namespace it builds the nodes --nodes names, from the same classes `ros2 run` starts, as
/<robot>/<node>: every robot keeps exactly the topics, parameters, services, lifecycle states and diagnostics it
has with one process per node, and its own driver_node with its own safety gate and watchdog. The ROS
arguments after --ros-args reach every node, as each node's own would: parameter files (their /**/<node>
sections for every robot, /<robot>/<node> for one), -p NAME:=VALUE (every hosted node that declares NAME),
--log-level. Namespace and node-name remaps are refused: --robots gives the namespaces. Without --robots one
robot is hosted in the root namespace.

The drivers are built first, and on SIGINT or SIGTERM, or when a node fails (which, as the death of a node's
process does in the one-process-per-node layout, stops the whole stack), every driver is told to switch off,
one after the other without waiting for replies (milliseconds for all), then each shuts down in order, before
anything else stops. The executor is rclpy's EventsExecutor: the wait-set executors rebuild their wait set
from every entity of every node on each wake-up, and with 60 nodes they ran 166-471 of the 2260 timer
callbacks a second (load 10).

A host's start and stop cost grows with the square of its DDS entities (each one created or destroyed
republishes the participant's list of all of them): destroying 20 robots' nodes took 2.7 s, 5 robots' 0.23 s,
so scripts/run_sim.sh starts one host per 5 robots.
"""
import argparse
import gc
import importlib
import os
import sys

import rclpy
from rclpy.exceptions import NameValidationException
from rclpy.validate_namespace import validate_namespace

from footpad_robot.node_runner import run_nodes

# What a robot's nodes can be: the executable's name -> module:class (each takes rclpy Node options).
HOSTED = {
    'driver_node': 'robot_driver.driver_node:DriverNode',
    'controller_node': 'robot_control.controller_node:ControllerNode',
    'gas_sensor_node': 'robot_driver.gas.sensor_node:GasSensorNode',
    'path_follower': 'robot_control.path_follower:PathFollower',
    'robot_markers': 'footpad_robot.robot_markers:RobotMarkers',
}
DEFAULT_NODES = ('driver_node', 'controller_node', 'gas_sensor_node')
FIRST = 'driver_node'  # built first, so its on_shutdown (high voltage off) runs before every other node's
REFUSED_REMAPS = ('__ns:=', '__node:=', '__name:=')


def parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog='fleet_host', description=__doc__.split('\n\n')[0],
        epilog='ROS arguments follow --ros-args, as for any node; `<node> --help` lists each node\'s parameters.')
    parser.add_argument('--robots', default='', help='comma-separated robot namespaces (robot1,robot2); '
                        'empty: one robot in the root namespace')
    parser.add_argument('--nodes', default=','.join(DEFAULT_NODES),
                        help=f'comma-separated nodes per robot, of: {", ".join(HOSTED)} (default: %(default)s)')
    return parser


def node_class(name):
    module, cls = HOSTED[name].split(':')
    return getattr(importlib.import_module(module), cls)


def plan(robots: str, nodes: str):
    """[(label, namespace, node name)] in build order (every robot's driver first), or ValueError saying why."""
    namespaces = [name.strip().strip('/') for name in robots.split(',') if name.strip()] or ['']
    for namespace in namespaces:
        if namespace:
            try:
                validate_namespace('/' + namespace)
            except NameValidationException as error:
                raise ValueError(f'--robots: {" ".join(str(error).split())}') from None
    if len(set(namespaces)) != len(namespaces):
        raise ValueError(f'--robots: namespaces must be distinct, got {robots!r}')
    kinds = [name.strip() for name in nodes.split(',') if name.strip()]
    unknown = [name for name in kinds if name not in HOSTED]
    if unknown or not kinds or len(set(kinds)) != len(kinds):
        raise ValueError(f'--nodes: {nodes!r}: give distinct names of {", ".join(HOSTED)}')
    kinds.sort(key=lambda kind: kind != FIRST)
    return [(f'{namespace}/{kind}' if namespace else kind, namespace, kind) for kind in kinds for namespace in namespaces]


def main(args=None) -> int:
    argv = sys.argv if args is None else args
    own = argv[1:argv.index('--ros-args')] if '--ros-args' in argv else argv[1:]
    options = parser().parse_args(own)  # --help prints and exits 0 here, before ROS starts
    try:
        built = plan(options.robots, options.nodes)
    except ValueError as error:
        print(f'fleet_host: {error}', file=sys.stderr)
        return 2
    ros_arguments = argv[argv.index('--ros-args'):] if '--ros-args' in argv else []
    remapped = [arg for arg in ros_arguments if any(remap in arg for remap in REFUSED_REMAPS)]
    if remapped:
        print(f'fleet_host: {remapped[0]} refused: --robots gives the namespaces, and the node names are the '
              'executables\'', file=sys.stderr)
        return 2
    classes = {kind: node_class(kind) for _, _, kind in built}
    factories = [(label, lambda namespace=namespace, cls=classes[kind]: cls(namespace=namespace or None))
                 for label, namespace, kind in built]
    drivers = [factory for factory, (_, _, kind) in zip(factories, built) if kind == FIRST]
    others = [factory for factory, (_, _, kind) in zip(factories, built) if kind != FIRST]
    from rclpy.experimental import EventsExecutor

    code = run_nodes('fleet_host', [drivers, others], argv, EventsExecutor)
    if args is None:  # the executable: once the nodes' handles are freed (they sit in reference cycles) and the
        # context with them, the DDS participant is gone and its peers have heard so; what is left is the
        # interpreter's own teardown of rclpy, numpy and numba, which took 7.7 s of a 5-robot host's stop at
        # load 21 (measured by hand) and does nothing a ROS peer would notice.
        gc.collect()
        rclpy.get_default_context().destroy()
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)
    return code


if __name__ == '__main__':
    sys.exit(main())
