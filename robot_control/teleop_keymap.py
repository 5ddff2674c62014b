"""Keyboard teleop keys, as teleop_twist_keyboard lays them out (pure: no terminal, no ROS)."""
from dataclasses import dataclass

# key -> (forward factor, turn factor); REP 103: turn > 0 is to the left.
MOVES = {
    'u': (1, 1), 'i': (1, 0), 'o': (1, -1),
    'j': (0, 1), 'l': (0, -1),
    'm': (-1, -1), ',': (-1, 0), '.': (-1, 1),
}
STOP_KEYS = ('k', ' ')
# key -> (speed factor, turn factor)
SCALES = {'q': (1.1, 1.1), 'z': (0.9, 0.9), 'w': (1.1, 1.0), 'x': (0.9, 1.0), 'e': (1.0, 1.1), 'c': (1.0, 0.9)}
MAX_SPEED_M_S = 0.5
MAX_TURN_RAD_S = 20.0

HELP = """\
footpad_robot teleop_key: reading the keyboard, publishing cmd_vel
---------------------------
Moving around:
   u    i    o
   j    k    l
   m    ,    .
i: forward   u/o: forward turning left/right   k or space: stop
The robot only drives forward and cannot turn on the spot: j/l (turn in place) and m , . (backward)
stop it, and the controller says why.
q/z : increase/decrease max speeds by 10%
w/x : increase/decrease only linear speed by 10%
e/c : increase/decrease only angular speed by 10%
anything else : stop
CTRL-C to quit (publishes a zero cmd_vel first)
"""


@dataclass
class Teleop:
    speed: float   # [m/s] for a full forward key
    turn: float    # [rad/s] for a full turn key
    forward: int = 0
    turning: int = 0

    def press(self, key: str) -> str:
        """Apply one key; returns what to show the user ('' when nothing changed worth a line)."""
        if key in MOVES:
            self.forward, self.turning = MOVES[key]
            return ''
        if key in SCALES:
            speed_factor, turn_factor = SCALES[key]
            self.speed = min(self.speed * speed_factor, MAX_SPEED_M_S)
            self.turn = min(self.turn * turn_factor, MAX_TURN_RAD_S)
            return self.status()
        self.forward = self.turning = 0
        return ''

    def twist(self):
        """(linear.x [m/s], angular.z [rad/s]) for the current key."""
        return self.forward * self.speed, self.turning * self.turn

    def status(self) -> str:
        return f'currently:\tspeed {self.speed:.4f} m/s\tturn {self.turn:.3f} rad/s'
