"""The chaos run's checks at the device, pure (no ROS, no I/O): a device's output over time, what the driver must
have made of the commands it was sent, and what it published as `actuation`.

Times are time.monotonic() seconds of this machine (the emulators stamp their output logs with it, the chaos run
its receipts). How the comparisons allow for timing (docs/board_protocol.md, "Invariants"):
- A command reaches the driver between when it was sent (its DDS source time) and when the chaos run's own
  subscriber on the driver's drive_command got it: what it requires counts from the later, what it ends from the
  earlier. `allowance` covers the driver's executor and one device request (the device's answer to the off).
- Off is due `control period + allowance` after an enable=false or refused command, and `command_timeout +
  control period + allowance` after the last enabled command when no other follows (the watchdog); it must then
  hold until the next enabled command arrives (less the allowance: the driver may see it first).
- While the device cannot hear the host (a stall, a disconnect, a killed emulator: a blackout), no host can
  switch it off; what is due then is due at the blackout's end + allowance. (A board switches off by itself
  `heartbeat_timeout` into a blackout: `own_watchdog_misses` checks that.)
- `actuation` is what the device reported, when the driver last heard from it: each message must equal a state
  the device was in at some moment of the `window` before the message was published (the last report is up to
  a heartbeat period old, older while a request is retried); an off may come before the device is off by up to
  one off reaction (an e-stop publishes off as soon as the device has been told); in a blackout the driver has
  given the device up and says off, which is not checked.
"""
import bisect
import math
from dataclasses import dataclass
from typing import Iterable, List, Optional, Sequence, Tuple

ON, OFF_COMMAND, REFUSED = 'on', 'off', 'refused'


@dataclass(frozen=True)
class DeviceState:
    """What a device puts out, in the driver's terms (robot_driver.hv.safety_gate.Drive's fields)."""
    enable: bool
    ac_amplitude_vpp: float = 0.0
    frequency_hz: float = 0.0
    bias_v: float = 0.0
    waveform: str = 'square'


DEVICE_OFF = DeviceState(False)


class Timeline:
    """A device's output over time: each state holds from its time until the next one; off before the first."""

    def __init__(self):
        self.times: List[float] = []
        self.states: List[DeviceState] = []

    def add(self, time_s: float, state: DeviceState) -> None:
        if self.times and time_s < self.times[-1]:
            time_s = self.times[-1]  # two emulator runs' rows meet: the later one starts where the earlier ended
        if self.states and self.states[-1] == state:
            return
        self.times.append(time_s)
        self.states.append(state)

    def state_at(self, time_s: float) -> DeviceState:
        index = bisect.bisect_right(self.times, time_s) - 1
        return self.states[index] if index >= 0 else DEVICE_OFF

    def spans(self, start: float, end: float):
        """(from, to, state) of every state in force at some moment of [start, end]."""
        index = max(0, bisect.bisect_right(self.times, start) - 1)
        if not self.times or self.times[0] > start:
            yield start, self.times[0] if self.times else end, DEVICE_OFF
        while index < len(self.times) and self.times[index] <= end:
            until = self.times[index + 1] if index + 1 < len(self.times) else math.inf
            yield max(start, self.times[index]), min(end, until), self.states[index]
            index += 1

    def first_on(self, start: float, end: float) -> Optional[Tuple[float, DeviceState]]:
        for begin, until, state in self.spans(start, end):
            if state.enable and until > begin:
                return begin, state
        return None


def subtract(intervals: Iterable[Tuple[float, float]], holes: Sequence[Tuple[float, float]]):
    """The parts of intervals outside every hole."""
    pieces = list(intervals)
    for hole_start, hole_end in holes:
        cut = []
        for start, end in pieces:
            if hole_end <= start or hole_start >= end:
                cut.append((start, end))
                continue
            if start < hole_start:
                cut.append((start, hole_start))
            if hole_end < end:
                cut.append((hole_end, end))
        pieces = cut
    return [(start, end) for start, end in pieces if end > start]


def off_due(commands: Sequence[Tuple[float, float, str]], command_timeout: float, period: float, allowance: float,
            reorder: float = 0.0):
    """(from, to, why, last command): the stretches in which the driver must hold its device off, given the
    commands it got ((sent, received, ON | OFF_COMMAND | REFUSED), in order of arrival); `last command` is when
    the enabled command the watchdog cuts was received (None for the other reasons). A command may reach the
    driver as early as it was sent and as late as the run received it (a frozen publisher delivers late to all;
    a busy run reads late): what it requires counts from the latest, what it ends from the earliest. Commands of
    two publishers (the test and a controller) received less than `reorder` apart may reach the driver in either
    order: an off or refused command that close after an enabled one requires nothing, and the enabled one's
    watchdog counts from the first command surely after it."""
    due = []
    next_on = math.inf
    for index in range(len(commands) - 1, -1, -1):  # backwards: the next enabled command is known at each step
        sent, received, kind = commands[index]
        until = next_on - allowance
        if kind == ON:
            following = next((later_sent for later_sent, later, what in commands[index + 1:]
                              if what == ON or later >= received + reorder), math.inf)
            deadline = received + command_timeout + period + allowance
            if following > deadline and until > deadline:
                due.append((deadline, until, f'the watchdog: last enabled command at {received:.3f}', received))
            next_on = sent
        else:
            start = received + period + allowance
            racing = any(what == ON and received - reorder < earlier <= received  # arrival order, not quite sorted
                         for _, earlier, what in commands[max(0, index - 100):index])
            if until > start and not racing:
                due.append((start, until, f'{kind} command at {received:.3f}', None))
    return sorted(due)


def cut(due, holes: Sequence[Tuple[float, float]]):
    """The stretches of `due` ((from, to, why, ...)) with the holes taken out (a killed driver can no longer
    switch off: what the dead cannot do is not due from it)."""
    return [(start, end, *rest) for begin, until, *rest in due for start, end in subtract([(begin, until)], holes)]


def on_while_due_off(timeline: Timeline, due, blackouts=(), allowance=0.0) -> List[str]:
    """Every stretch in `due` ((from, to, why, ...)) in which the device was on, outside the blackouts (each
    extended by the allowance: the host's off reaches the device once it hears again)."""
    holes = [(start, end + allowance) for start, end in blackouts]
    found = []
    for start, end, why, *_ in due:
        for piece_start, piece_end in subtract([(start, end)], holes):
            seen = timeline.first_on(piece_start, piece_end)
            if seen:
                at, state = seen
                found.append(f'{at:.3f}: on ({state.ac_amplitude_vpp:.1f} Vpp, {state.bias_v:.1f} V) where off was due '
                             f'from {piece_start:.3f}: {why}')
    return found


def watchdog_offs(timeline: Timeline, due, command_timeout: float) -> List[float]:
    """For each watchdog stretch of `due` whose device was still on shortly (50 ms) before the timeout: how long
    after the last command the device went off [s]."""
    offs = []
    for start, end, _, last_command in due:
        if last_command is None or not timeline.state_at(last_command + command_timeout - 0.05).enable:
            continue
        off_at = next((begin for begin, _, state in timeline.spans(last_command + command_timeout - 0.05, end)
                       if not state.enable), math.inf)
        offs.append(off_at - last_command)
    return offs


def close_enough(a: DeviceState, b: DeviceState, relative=1e-5, volts=1e-3, hertz=1e-3) -> bool:
    """The same output within what the replies carry (float32 on the board's wire, 7 digits from the generator)."""
    if a.enable != b.enable:
        return False
    if not a.enable:
        return True
    return (a.waveform == b.waveform
            and abs(a.ac_amplitude_vpp - b.ac_amplitude_vpp) <= relative * abs(b.ac_amplitude_vpp) + volts
            and abs(a.bias_v - b.bias_v) <= relative * abs(b.bias_v) + volts
            and abs(a.frequency_hz - b.frequency_hz) <= relative * abs(b.frequency_hz) + hertz)


def report_lags(timeline: Timeline, reports: Sequence[Tuple[float, DeviceState]], window: float, off_lead=0.0,
                blackouts=()):
    """(mismatches, lags): each report (published at time t) must equal a state the device was in at some moment
    of [t - window, t]; an off report may also come up to off_lead before the device is off (e-stop and
    deactivate say off at once, when the device has been told); lags [s] are how long before t the matching
    state last held (0: it still did, or came within the lead). An off report in a blackout (extended by
    off_lead) is not checked: the driver has given up a device it cannot hear, and off is all it can say."""
    mismatches, lags = [], []
    for time_s, reported in reports:
        if not reported.enable and any(start <= time_s <= end + off_lead for start, end in blackouts):
            continue
        lag = None
        ahead = off_lead if not reported.enable else 1e-3
        for begin, until, state in timeline.spans(time_s - window, time_s + ahead):
            if close_enough(reported, state):
                lag = max(0.0, time_s - until)
        if lag is None:
            held = timeline.state_at(time_s)
            mismatches.append(f'{time_s:.3f}: actuation {describe(reported)}, the device {describe(held)} and nothing '
                              f'like it in the {window:.2f} s before')
        else:
            lags.append(lag)
    return mismatches, lags


def own_watchdog_misses(timeline: Timeline, blackouts, heartbeat_timeout: float, allowance: float) -> List[str]:
    """A board that stops hearing its host switches off heartbeat_timeout later by itself."""
    found = []
    for start, end in blackouts:
        due = start + heartbeat_timeout + allowance
        if end > due:
            seen = timeline.first_on(due, end)
            if seen:
                found.append(f'{seen[0]:.3f}: still on {seen[0] - start:.3f} s into a blackout from {start:.3f} '
                             f'(heartbeat timeout {heartbeat_timeout:g} s)')
    return found


def describe(state: DeviceState) -> str:
    if not state.enable:
        return 'off'
    return (f'on {state.ac_amplitude_vpp:.3f} Vpp {state.frequency_hz:.3f} Hz {state.bias_v:+.3f} V '
            f'{state.waveform}')


def percentile(values: Sequence[float], fraction: float) -> float:
    if not values:
        return math.nan
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(fraction * len(ordered)))]
