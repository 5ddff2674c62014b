"""The emulated generator's record of its outputs, what they put on the robot, and the invariants that record
must satisfy.

scpi_emulator --output-log PATH writes one CSV row per change of either channel (output on/off, function,
frequency, amplitude, offset, load), stamped with time.monotonic() and the TCP port of the client whose command
made the change, so a test or a chaos run can check at the instrument what driver_node promises
(docs/hardware.md, "Invariants at the generator"). The robot gets the amplifier's gain times what the generator
makes across the amplifier's high-impedance input: the displayed amplitude when the output is set to high
impedance, (load + 50 ohm) / load times it when the instrument is told of a finite load (it then raises its
source voltage to make the displayed value across that load).

The driver's own changes (every row but those `outside(record)` says an outside client made, and those that follow
one while a setting it changed stands with its output on) must keep, at the robot:
- within limits: the AC amplitude at most max_vpp, |bias| at most max_abs_bias_v, the frequency in the band
  while the AC output is on, no offset on the AC channel and no swing on the bias channel;
- slew: each change of the amplitude or of the bias is at most its slew rate times the time since that quantity
  last changed, and at most one control period's worth (the gate's steps; the device link limits what it sends
  by the time since its previous change was done, so delays never bunch steps together); switching on starts
  within one such step of 0 V; switching an output off may happen at once.
Changes by an outside client (the front panel, another controller) cannot be prevented; `outside_reactions`
gives how long each stood with an output on (until switched off or written over), for the caller to bound.
Pure: no I/O beyond the file, no ROS.
"""
import math
from dataclasses import dataclass
from typing import Iterable, Iterator, List, Optional, Tuple

from robot_driver.hv.change_log import ChangeLogWriter, read_change_log

SOURCE_IMPEDANCE_OHM = 50.0
CHANNEL_FIELDS = ('output', 'function', 'frequency_hz', 'amplitude_vpp', 'offset_v', 'load_ohm')
HEADER = ('time_s', 'client', *(f'ch{number}_{name}' for number in (1, 2) for name in CHANNEL_FIELDS))
TOLERANCE_V = 1e-3  # [V at the robot]: the rows carry 9 significant digits of generator volts


@dataclass(frozen=True)
class ChannelRecord:
    output: bool
    function: str
    frequency_hz: float
    amplitude_vpp: float
    offset_v: float
    load_ohm: float  # math.inf: high impedance

    def gain_at_the_amplifier(self) -> float:
        """The generator's voltage across the amplifier's high-impedance input, per displayed volt."""
        return 1.0 if math.isinf(self.load_ohm) else (self.load_ohm + SOURCE_IMPEDANCE_OHM) / self.load_ohm


@dataclass(frozen=True)
class GeneratorRecord:
    time_s: float
    client: int  # the TCP port of the client whose command made this change (0: the instrument's own start)
    ch1: ChannelRecord
    ch2: ChannelRecord


@dataclass(frozen=True)
class AtTheRobot:
    """What one record puts on the robot through an amplifier of the given gain [V]."""
    ac_vpp: float          # body electrodes: CH1's swing (0 while CH1 is off)
    ac_offset_v: float     # ... and its DC part
    frequency_hz: float
    bias_v: float          # footpads: CH2's DC level (0 while CH2 is off)
    bias_swing_vpp: float  # ... and any swing on it
    on: bool               # both outputs on: what the driver calls enable

    @staticmethod
    def of(record: GeneratorRecord, gain: float) -> 'AtTheRobot':
        ac, bias = record.ch1, record.ch2
        ac_scale = gain * ac.gain_at_the_amplifier() if ac.output else 0.0
        bias_scale = gain * bias.gain_at_the_amplifier() if bias.output else 0.0
        return AtTheRobot(ac_vpp=(ac.amplitude_vpp if ac.function != 'DC' else 0.0) * ac_scale,
                          ac_offset_v=ac.offset_v * ac_scale, frequency_hz=ac.frequency_hz,
                          bias_v=bias.offset_v * bias_scale,
                          bias_swing_vpp=(bias.amplitude_vpp if bias.function != 'DC' else 0.0) * bias_scale,
                          on=ac.output and bias.output)


class OutputLogWriter(ChangeLogWriter):
    """Appends a row whenever a command changed either channel (the emulator calls record after each)."""

    def __init__(self, path):
        super().__init__(path, HEADER)

    def record(self, channels, now: float, client: int) -> None:
        """channels: {1: emulator Channel, 2: Channel}."""
        state = tuple(getattr(channels[number], name) for number in (1, 2) for name in CHANNEL_FIELDS)
        if not self.changed(state):
            return
        values = [f'{now:.9f}', str(client)]
        for index, value in enumerate(state):
            name = CHANNEL_FIELDS[index % len(CHANNEL_FIELDS)]
            values.append(str(int(value)) if name == 'output' else value if name == 'function' else f'{value:.9g}')
        self.write(','.join(values))


def _generator_record(row: dict) -> GeneratorRecord:
    channels = [ChannelRecord(output=row[f'ch{n}_output'] == '1', function=row[f'ch{n}_function'],
                              **{name: float(row[f'ch{n}_{name}']) for name in CHANNEL_FIELDS[2:]})
                for n in (1, 2)]
    return GeneratorRecord(float(row['time_s']), int(row['client']), *channels)


def read_output_log(path) -> List[GeneratorRecord]:
    """The rows of a log written by OutputLogWriter (a row cut short by a killed emulator is skipped)."""
    return read_change_log(path, _generator_record)


def _settings(record: GeneratorRecord) -> dict:
    """What of each channel acts on the robot ((channel, field) -> value): a DC channel's frequency and
    amplitude do not."""
    found = {}
    for number, channel in ((1, record.ch1), (2, record.ch2)):
        for name in CHANNEL_FIELDS:
            dc_only = channel.function == 'DC' and name in ('frequency_hz', 'amplitude_vpp')
            found[number, name] = None if dc_only else getattr(channel, name)
    return found


def _attributed(records: Iterable[GeneratorRecord], outside) -> Iterator[Tuple[GeneratorRecord, bool]]:
    """(record, the outside's?): an outside change's record is the outside's, and so is every record of the
    driver after it while a setting it changed still stands (the driver has neither written it again nor held
    that channel off since: the record carries what the outside client set). An output the driver switches on
    with such a setting is the outside's doing too: it raced the driver between its read-back and its switch-on
    (nothing over a raw socket can lock it out)."""
    standing, before = set(), None
    for record in records:
        settings = _settings(record)
        changed = {key for key, value in settings.items() if before is None or before[key] != value}
        if outside(record):
            standing |= changed
            yield record, True
        else:
            standing -= changed
            # a channel the driver holds off puts nothing of it out; it writes its own settings before switching on
            standing -= {(number, name) for number, name in standing if not settings[number, 'output']}
            yield record, bool(standing)
        before = settings


def drivers_records(records: Iterable[GeneratorRecord], outside) -> List[GeneratorRecord]:
    """The records the driver answers for (`_attributed`); how long the outside's stood with an output on is
    `outside_reactions`' to bound."""
    return [record for record, by_outside in _attributed(records, outside) if not by_outside]


def violations(records: Iterable[GeneratorRecord], gain: float, limits, outside=lambda record: False) -> List[str]:
    """Every breach of the invariants above by the driver's changes, as text (empty: the record is clean).
    limits: the gate's (robot_driver.hv.safety_gate.GateLimits: limits, slew rates, control period). Only the
    driver's records count (`drivers_records`): an outside change, and what follows it until the outputs are off,
    is not the driver's step."""
    records = list(records)
    found = [f'{record.time_s:.6f}: {problem}' for record in drivers_records(records, outside)
             for problem in _beyond_limits(AtTheRobot.of(record, gain), limits)]
    for change in _changes(records, gain, limits, outside):
        since = change.since_s
        step_limit = change.slew * (limits.control_period_s if since is None else min(since, limits.control_period_s))
        if abs(change.after - change.before) > step_limit + TOLERANCE_V:
            found.append(f'{change.time_s:.6f}: {change.name} stepped {change.before:.3f} -> {change.after:.3f} '
                         + ('switching on' if since is None else f'{1000 * since:.3f} ms after its last change')
                         + f' (at most {step_limit:.3f} at {change.slew:.0f}/s, one control period at most)')
    return sorted(found)


@dataclass(frozen=True)
class Change:
    time_s: float
    name: str      # 'ac_vpp' or 'bias_v'
    before: float  # [V at the robot]
    after: float
    since_s: Optional[float]  # since this quantity last changed; None: its channel just went on
    slew: float    # its slew limit [V/s]


def _changes(records, gain, limits, outside) -> Iterator[Change]:
    """Every change of the AC amplitude or the bias by the driver while its channel is on (switching on
    included), each compared with the driver's record before it. The first record of the driver's after the
    outside's (`_attributed`) is where it takes over again: what it holds then is compared with nothing, and its
    next change may be one control period's worth."""
    channels = {'ac_vpp': ('ch1', limits.amplitude_slew_vpp_per_s), 'bias_v': ('ch2', limits.bias_slew_v_per_s)}
    previous = None
    changed_at = {}  # quantity -> when it last changed while its channel was on
    taking_over = False
    for record, by_outside in _attributed(records, outside):
        if by_outside:
            taking_over = True
            continue
        robot = AtTheRobot.of(record, gain)
        for name, (channel, slew) in channels.items():
            value = getattr(robot, name)
            if not getattr(record, channel).output:
                changed_at.pop(name, None)  # off: at once is allowed
                continue
            before = getattr(previous, name) if previous is not None else 0.0
            if taking_over:
                changed_at[name] = -math.inf  # when it last changed is the outside's story: one period's worth next
            elif name not in changed_at:
                yield Change(record.time_s, name, before, value, None, slew)
                changed_at[name] = record.time_s
            elif value != before:
                yield Change(record.time_s, name, before, value, record.time_s - changed_at[name], slew)
                changed_at[name] = record.time_s
        previous, taking_over = robot, False


def _beyond_limits(robot: AtTheRobot, limits) -> List[str]:
    problems = []
    if robot.ac_vpp > limits.max_vpp + TOLERANCE_V:
        problems.append(f'AC amplitude {robot.ac_vpp:.3f} Vpp above {limits.max_vpp:g}')
    if abs(robot.bias_v) > limits.max_abs_bias_v + TOLERANCE_V:
        problems.append(f'bias {robot.bias_v:.3f} V beyond +-{limits.max_abs_bias_v:g}')
    if abs(robot.ac_offset_v) > TOLERANCE_V or robot.bias_swing_vpp > TOLERANCE_V:
        problems.append(f'offset {robot.ac_offset_v:.3f} V on the AC channel or {robot.bias_swing_vpp:.3f} Vpp '
                        'swing on the bias channel')
    if robot.ac_vpp > 0.0 and not limits.min_frequency_hz <= robot.frequency_hz <= limits.max_frequency_hz:
        problems.append(f'frequency {robot.frequency_hz:g} Hz outside {limits.min_frequency_hz:g}-'
                        f'{limits.max_frequency_hz:g}')
    return problems


def outside_reactions(records: List[GeneratorRecord], outside) -> List[Tuple[float, float]]:
    """(start, seconds): each stretch in which what an outside client set stood with an output on, until both
    outputs were off or the driver had written over it (math.inf: not within the record). An outside change made
    with the outputs off counts from when an output went on with it (the driver, not knowing yet)."""
    reactions, since = [], None
    for record, by_outside in _attributed(records, outside):
        on = record.ch1.output or record.ch2.output
        if since is None and by_outside and on:
            since = record.time_s
        elif since is not None and not (by_outside and on):
            reactions.append((since, record.time_s - since))
            since = None
    if since is not None:
        reactions.append((since, math.inf))
    return reactions


def largest_steps(records: Iterable[GeneratorRecord], gain: float, limits, outside=lambda record: False):
    """(amplitude step [Vpp], bias step [V], fastest amplitude change [Vpp/s], fastest bias change [V/s]) at the
    robot among the driver's changes (switching on counts as a step, not as a rate; switching off not at all)."""
    steps = {'ac_vpp': 0.0, 'bias_v': 0.0}
    rates = {'ac_vpp': 0.0, 'bias_v': 0.0}
    for change in _changes(records, gain, limits, outside):
        size = abs(change.after - change.before)
        steps[change.name] = max(steps[change.name], size)
        if change.since_s:
            rates[change.name] = max(rates[change.name], size / change.since_s)
    return steps['ac_vpp'], steps['bias_v'], rates['ac_vpp'], rates['bias_v']
