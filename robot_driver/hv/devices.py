"""What driver_node needs of a high-voltage device, whichever it is: connect, apply a drive, off, close.

Backends (robot_driver.backends.open_device picks one): robot_driver.board.client.BoardClient (the untethered
board, serial protocol, through a pyserial URL: /dev/ttyUSB0, socket://127.0.0.1:5555, loop://) and
robot_driver.generator.client.GeneratorClient (waveform generator + HV amplifier, SCPI through a VISA resource
string, held by a guard process). In sim mode there is no device: the gate's output is published as it is.
"""
from dataclasses import dataclass, field
from typing import Dict, List, Optional

import serial

from robot_driver.hv.safety_gate import Drive, GateLimits


class DeviceError(Exception):
    """The device is gone or not answering: close it and reconnect."""


class DeviceHeld(DeviceError):
    """The device is another driver's: its port or lock is taken, or it is bound to another host session. The
    driver retries; a driver that is also not alone on its robot's actuation topic goes to standby."""


class DeviceMismatch(DeviceError):
    """The device reports an output other than the one it was given: someone else changed it (front panel,
    another controller) or it was reset. Handled like a loss: output off, close, reconnect, fresh command."""


class Superseded(Exception):
    """The drive being applied is no longer wanted (its deadline passed, or off was asked): the device gave up
    on the request it was resending, its state is unknown, and the link applies the present target at once."""


class DeviceRefused(Exception):
    """The device answered but refused what it was asked; it is still connected, its output is off."""


class WaveformUnsupported(DeviceRefused):
    """The device cannot make this waveform at all: asking again is pointless."""

    def __init__(self, waveform: str, text: str):
        super().__init__(text)
        self.waveform = waveform


@dataclass
class DeviceInfo:
    """Who answered on connect, and the limits it enforces itself (None where it has no such limit)."""
    description: str
    limits: Optional[GateLimits] = None
    details: Dict[str, str] = field(default_factory=dict)


@dataclass
class DeviceReadings:
    """What a device reported since the last poll."""
    adc: List = field(default_factory=list)      # (channel, raw, voltage_v) tuples
    battery_v: Optional[float] = None
    status: Dict[str, str] = field(default_factory=dict)
    warnings: List[str] = field(default_factory=list)


class Device:
    """The interface; every method may raise DeviceError (DeviceMismatch among them), apply may raise
    DeviceRefused or Superseded.

    `off_wanted()` (set by the device link) says whether the output must go off now; a device that resends a
    request its device did not answer asks it before each resend and, when it says so, raises Superseded
    instead of resending a drive that is no longer wanted (the link then sends the off at once).
    `ramps_by_itself`: the device limits its own slew whatever it is sent (the board's firmware); otherwise the
    link hands it only changes the gate's slew limits allow in the time since its previous change."""

    ramps_by_itself = False

    @staticmethod
    def off_wanted() -> bool:
        return False

    def connect(self) -> DeviceInfo:
        raise NotImplementedError

    def apply(self, drive: Drive) -> Drive:
        """Put drive on the output (drive.enable False: output off) and return the drive the device reports it
        is putting out: read back where the device can be read, else what it confirmed. Called every heartbeat
        period. DeviceMismatch when the device reports something else than it was given."""
        raise NotImplementedError

    def poll(self) -> DeviceReadings:
        raise NotImplementedError

    def off(self) -> None:
        self.apply(Drive())

    def close(self) -> None:
        raise NotImplementedError


class SerialDevice(Device):
    """A device on a pyserial URL: opening it, handing out readings, closing it."""

    def __init__(self, port: str):
        self.port = port
        self._serial: Optional[serial.SerialBase] = None
        self._readings = DeviceReadings()

    def _open(self, **settings) -> None:
        self.close()
        try:
            self._serial = serial.serial_for_url(self.port, **settings)
            self._serial.reset_input_buffer()
        except (serial.SerialException, OSError, ValueError) as error:
            self._serial = None
            raise DeviceError(f'cannot open {self.port}: {error}') from error

    def poll(self) -> DeviceReadings:
        readings, self._readings = self._readings, DeviceReadings()
        return readings

    def close(self) -> None:
        if self._serial is not None:
            try:
                self._serial.close()
            except (serial.SerialException, OSError):
                pass
        self._serial = None

