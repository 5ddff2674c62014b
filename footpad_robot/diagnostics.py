"""A node's status on `diagnostics` (diagnostic_msgs/DiagnosticArray): a level, a message, key/values.

The topic name is relative, so a namespace per robot keeps each robot's diagnostics apart. The status name
is the node's fully qualified name, which is what a diagnostics aggregator or rqt_robot_monitor groups by.
"""
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

OK = DiagnosticStatus.OK
WARN = DiagnosticStatus.WARN
ERROR = DiagnosticStatus.ERROR
STALE = DiagnosticStatus.STALE


class DiagnosticsPublisher:
    """Publishes one DiagnosticStatus per call for its node (or, with topic and name, for one part of it, such
    as one robot of a simulated fleet on `<ns>/diagnostics`)."""

    def __init__(self, node, hardware_id: str = '', topic: str = 'diagnostics', name: str = ''):
        self._node = node
        self._hardware_id = hardware_id
        self._name = name
        self._publisher = node.create_publisher(DiagnosticArray, topic, 10)

    def publish(self, level, message: str, values=None) -> DiagnosticArray:
        """Publish level (OK/WARN/ERROR/STALE), message and values ({key: anything str() can show})."""
        status = DiagnosticStatus(
            level=level, name=self._name or self._node.get_fully_qualified_name(), message=message,
            hardware_id=self._hardware_id,
            values=[KeyValue(key=str(key), value=str(value)) for key, value in (values or {}).items()])
        array = DiagnosticArray(status=[status])
        array.header.stamp = self._node.get_clock().now().to_msg()
        self._publisher.publish(array)
        return array
