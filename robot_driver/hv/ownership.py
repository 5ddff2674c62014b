"""One driver per robot: how an active driver decides whether the robot is already driven by another one.

Pure logic, no ROS: driver_node says when it started and, each time it looks, how many other publishers the
ROS graph shows on its `actuation` topic. A robot's actuation topic has one driver; a second one would make
the simulator (or whoever listens) jump between two outputs, and stopping either would step the other's in.

DDS discovery is not instant: a process started now may take up to Fast DDS's announcement period (3 s by
default, measured here: 0-2.8 s) to see a driver that was already running. So:
- Activation is refused outright when another publisher is visible already.
- Until `discovery_s` after its start, an active driver stays silent (publishes nothing, output off): another
  publisher seen then means an older driver (or one started at the same time): this one yields (standby).
- After that its view of the graph is complete. It owns the topic; a publisher appearing later is a newcomer
  (which yields in its own discovery time) or a foreign node: the owner keeps control and reports it.
An activation long after the start checks at once and is silent for no time at all. Two drivers started
within one discovery time of each other both yield: neither drives, both say why.
A discovery slower than `discovery_s` makes a newcomer take itself for the owner. A real device settles it: a
driver whose device is held by another driver (its lock, its session: `device_held`) and that never had it
was not first, and yields when it sees another publisher on its topic.
"""
from dataclasses import dataclass

CLAIMING = 'claiming'    # silent, output off, looking for an older driver
OWNER = 'owner'          # drives; nobody else seen
CONTESTED = 'contested'  # drives (was first); another publisher is on its topic
YIELD = 'yield'          # another driver was there first (or came at the same time): go to standby
INACTIVE = 'inactive'


@dataclass
class OwnershipClaim:
    discovery_s: float
    started_at: float  # when the node joined the ROS graph [s]
    active: bool = False

    def activate(self, others: int) -> bool:
        """False (refused) if another publisher is visible already."""
        self.active = others == 0
        return self.active

    def deactivate(self) -> None:
        self.active = False

    def discovering(self, now: float) -> bool:
        return now - self.started_at < self.discovery_s

    def verdict(self, now: float, others: int, device_held: bool = False) -> str:
        """What the driver is, given the other publishers on its topic it sees now and whether its device
        answered that it is another driver's."""
        if not self.active:
            return INACTIVE
        if self.discovering(now):
            return YIELD if others > 0 else CLAIMING
        if others > 0:
            return YIELD if device_held else CONTESTED
        return OWNER
