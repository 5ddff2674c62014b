"""A device emulator's CSV record of its applied output: a row each time the output changed, and reading the
rows back. Shared by board_emulator and scpi_emulator (robot_driver/board/output_log.py,
robot_driver/generator/output_log.py say what their rows hold and which invariants they must satisfy).
Pure: no I/O beyond the file, no ROS.
"""
import csv
from typing import Callable, List, Sequence, TypeVar

Record = TypeVar('Record')


class ChangeLogWriter:
    """Writes the header, then a row whenever the state given differs from the last row's (no file: nothing)."""

    def __init__(self, path, header: Sequence[str]):
        self.file = open(path, 'w', buffering=1) if path else None
        self.last = None
        if self.file:
            self.file.write(','.join(header) + '\n')

    def changed(self, state) -> bool:
        """True (and state remembered) when a row is due: there is a file and state is new."""
        if self.file is None or state == self.last:
            return False
        self.last = state
        return True

    def write(self, row: str) -> None:
        self.file.write(row + '\n')

    def close(self) -> None:
        if self.file:
            self.file.close()


def read_change_log(path, parse: Callable[[dict], Record]) -> List[Record]:
    """parse(row) of every row of a log written by ChangeLogWriter; a row cut short by a killed emulator
    (parse raises TypeError, ValueError or KeyError) is skipped."""
    records = []
    with open(path, newline='') as handle:
        for row in csv.DictReader(handle):
            try:
                records.append(parse(row))
            except (TypeError, ValueError, KeyError):
                continue
    return records
