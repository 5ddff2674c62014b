"""A node's status on `/diagnostics` (diagnostic_msgs/DiagnosticArray): a level, a message, key/values.

The topic is absolute, `/diagnostics`, where the ROS tools (diagnostic_aggregator, rqt_robot_monitor, the
`ros2 topic echo /diagnostics` habit) listen, whatever the node's namespace. So that a fleet's statuses stay
apart there, each status name starts with the node's fully qualified name (`/robot2/controller_node`), and
hardware_id names the hardware the status is about: a device where the node has one (a port, `sim`), else the
robot the node serves (its namespace, `robot2`; `footpad_robot` outside a namespace).
"""
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

OK = DiagnosticStatus.OK
WARN = DiagnosticStatus.WARN
ERROR = DiagnosticStatus.ERROR
STALE = DiagnosticStatus.STALE
TOPIC = '/diagnostics'
QUEUE_DEPTH = 10


def status_name(node, part: str = '') -> str:
    """`/ns/node` or, for one part of a node, `/ns/node: part` (diagnostic_updater's `node: task` style)."""
    name = node.get_fully_qualified_name()
    return f'{name}: {part}' if part else name


def robot_hardware_id(namespace: str) -> str:
    """The robot a software node serves, from its namespace: '/robot2' -> 'robot2', '/' -> 'footpad_robot'."""
    return namespace.strip('/') or 'footpad_robot'


class DiagnosticsPublisher:
    """Publishes one DiagnosticStatus per call for its node (or, with name, for one part of it, such as one
    robot of a simulated fleet)."""

    def __init__(self, node, hardware_id: str = '', name: str = ''):
        self._node = node
        self._hardware_id = hardware_id or robot_hardware_id(node.get_namespace())
        self._name = name or status_name(node)
        self._publisher = node.create_publisher(DiagnosticArray, TOPIC, QUEUE_DEPTH)

    def publish(self, level, message: str, values=None) -> DiagnosticArray:
        """Publish level (OK/WARN/ERROR/STALE), message and values ({key: anything str() can show})."""
        status = DiagnosticStatus(
            level=level, name=self._name, message=message, hardware_id=self._hardware_id,
            values=[KeyValue(key=str(key), value=str(value)) for key, value in (values or {}).items()])
        array = DiagnosticArray(status=[status])
        array.header.stamp = self._node.get_clock().now().to_msg()
        self._publisher.publish(array)
        return array
