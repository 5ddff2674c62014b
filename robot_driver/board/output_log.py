"""The board's record of the output it applies, and the invariants that record must satisfy.

board_emulator --output-log PATH writes one CSV row per change of the applied output (the booster's setting,
which ramps towards the host's setpoint), stamped with time.monotonic(), so a test or a chaos run can check at
the electrodes what the firmware promises whatever the host sends (docs/board_protocol.md, "Invariants"):
- within limits: 0 <= amplitude <= max_vpp, |pad| <= max_pad_v, frequency inside the band while on;
- slew: between two rows both on, amplitude and each pad change by no more than their slew rate times the
  time between the rows; switching on starts at 0 V; switching off may happen at once (off is the safe state).
  Rows with the same stamp and the same on/off are one instant (the emulator handled a request and ramped in
  one pass): the slew is checked from the output before that instant to the last row of it.
Pure: no I/O beyond the file, no ROS.
"""
import math
from dataclasses import dataclass
from typing import Iterable, List

from robot_driver.board.firmware import FirmwareLimits
from robot_driver.hv.change_log import ChangeLogWriter, read_change_log

HEADER = ('time_s', 'enable', 'ac_amplitude_vpp', 'frequency_hz', 'left_pad_v', 'right_pad_v', 'delivered_vpp',
          'battery_v')
TOLERANCE = 1e-6  # [V]: the rows carry 6 decimals of volts
TIME_TOLERANCE = 1e-8  # [s]: and 9 of seconds, each rounded


@dataclass(frozen=True)
class OutputRecord:
    time_s: float
    enable: bool
    ac_amplitude_vpp: float
    frequency_hz: float
    left_pad_v: float
    right_pad_v: float
    delivered_vpp: float
    battery_v: float


class OutputLogWriter(ChangeLogWriter):
    """Appends a row whenever the firmware's applied output changed since the last row."""

    def __init__(self, path):
        super().__init__(path, HEADER)

    def record(self, firmware, now: float) -> None:
        out = firmware.output
        if self.changed(out):
            self.write(f'{now:.9f},{int(bool(out.enable))},{out.ac_amplitude_vpp:.6f},{out.frequency_hz:.3f},'
                       f'{out.left_pad_v:.6f},{out.right_pad_v:.6f},{firmware.hv_rail_v:.6f},'
                       f'{firmware.battery.voltage:.4f}')


def _output_record(row: dict) -> OutputRecord:
    values = {name: float(row[name]) for name in HEADER}
    return OutputRecord(**{**values, 'enable': values['enable'] > 0.5})


def read_output_log(path) -> List[OutputRecord]:
    """The rows of a log written by OutputLogWriter (a row cut short by a killed emulator is skipped)."""
    return read_change_log(path, _output_record)


def instants(records: Iterable[OutputRecord]) -> List[OutputRecord]:
    """The rows with rows of the same stamp and the same on/off merged into the last of them (what the electrodes
    held from that instant on); a switch off and on again within one stamp stays three rows."""
    last = []
    for record in records:
        if last and abs(record.time_s - last[-1].time_s) <= TIME_TOLERANCE and record.enable == last[-1].enable:
            last[-1] = record
        else:
            last.append(record)
    return last


def violations(records: Iterable[OutputRecord], limits: FirmwareLimits = FirmwareLimits()) -> List[str]:
    """Every breach of the invariants above for a board with these limits, as text (empty: the record is clean)."""
    records = list(records)
    found = []
    for record in records:
        if record.enable and not (-TOLERANCE <= record.ac_amplitude_vpp <= limits.max_vpp + TOLERANCE
                                  and max(abs(record.left_pad_v), abs(record.right_pad_v)) <= limits.max_pad_v
                                  + TOLERANCE
                                  and limits.min_frequency_hz <= record.frequency_hz <= limits.max_frequency_hz):
            found.append(f'{record.time_s:.6f}: output beyond the limits: {record}')
    previous = None
    for record in instants(records):
        if previous is not None and record.enable:
            if not previous.enable:
                if max(abs(record.ac_amplitude_vpp), abs(record.left_pad_v), abs(record.right_pad_v)) > TOLERANCE:
                    found.append(f'{record.time_s:.6f}: switched on at {record.ac_amplitude_vpp:.3f} Vpp, '
                                 f'pads {record.left_pad_v:.3f}/{record.right_pad_v:.3f} V, not from 0 V')
            else:
                dt = record.time_s - previous.time_s
                for name, slew in (('ac_amplitude_vpp', limits.amplitude_slew_vpp_per_s),
                                   ('left_pad_v', limits.pad_slew_v_per_s), ('right_pad_v', limits.pad_slew_v_per_s)):
                    step = abs(getattr(record, name) - getattr(previous, name))
                    if step > slew * (max(0.0, dt) + TIME_TOLERANCE) + 2 * TOLERANCE:
                        found.append(f'{record.time_s:.6f}: {name} stepped {step:.3f} in {1000 * dt:.3f} ms '
                                     f'({step / dt if dt > 0 else math.inf:.0f}/s, limit {slew:.0f}/s)')
        previous = record
    return found


def largest_rates(records: Iterable[OutputRecord]):
    """(amplitude [Vpp/s], pad [V/s]): the fastest change seen between two rows both on, for reports."""
    amplitude = pad = 0.0
    previous = None
    for record in instants(records):
        if previous is not None and previous.enable and record.enable and record.time_s > previous.time_s:
            dt = record.time_s - previous.time_s
            amplitude = max(amplitude, abs(record.ac_amplitude_vpp - previous.ac_amplitude_vpp) / dt)
            pad = max(pad, abs(record.left_pad_v - previous.left_pad_v) / dt,
                      abs(record.right_pad_v - previous.right_pad_v) / dt)
        previous = record
    return amplitude, pad
