"""The waveform generator's SCPI, pure: identity check, the drive as command strings, error queue replies, and the
read-back: what the instrument reports on its outputs, compared with what the drive should make.

Wiring (docs/hardware.md): a RIGOL DG1000Z-series generator feeds a two-channel high-voltage amplifier of
gain `amplifier_gain` [V/V]; both generator outputs are set to high impedance (the amplifier inputs are).
- CH1 -> amplifier A -> PVDF body electrodes: the AC drive, square (or sine) at frequency_hz with
  amplitude ac_amplitude_vpp / gain, no offset.
- CH2 -> amplifier B -> footpad electrodes: the DC bias, bias_v / gain.
Output off = both channels' outputs off.
"""
import math
from dataclasses import dataclass
from typing import Dict, List, Optional, Tuple

from robot_driver.hv.safety_gate import Drive, GateLimits

MANUFACTURER = 'RIGOL TECHNOLOGIES'
KNOWN_MODELS = ('DG1022Z', 'DG1032Z', 'DG1062Z')  # DG1000Z series: the SCPI subset below is theirs
AC_CHANNEL = 1
BIAS_CHANNEL = 2
# DG1000Z output into a high-impedance load: at most 20 Vpp, and |offset| + amplitude / 2 <= 10 V.
MAX_VPP_HIGH_Z = 20.0
MAX_ABS_V_HIGH_Z = 10.0
MIN_FREQUENCY_HZ = 1e-6
MAX_SQUARE_HZ = 25e6
FUNCTIONS = {'square': 'SQU', 'sine': 'SIN'}
WAVEFORMS = {code: name for name, code in FUNCTIONS.items()}
HIGH_Z_REPLY_MIN = 1e30  # :OUTPn:IMP? answers 9.900000E+37 for high impedance
# Read-back agrees when within these (replies carry 7 significant digits; the instrument rounds to its resolution)
READBACK_RELATIVE = 1e-5
READBACK_VOLTS = 1e-3  # at the generator: 0.1 V at the robot through a gain of 100
CHANNELS = (AC_CHANNEL, BIAS_CHANNEL)


@dataclass(frozen=True)
class Identity:
    manufacturer: str
    model: str
    serial: str
    firmware: str


def parse_identity(reply: str) -> Identity:
    """The four fields of an *IDN? reply; ValueError when it has not exactly four."""
    parts = [part.strip() for part in reply.strip().split(',')]
    if len(parts) != 4 or not all(parts):
        raise ValueError(f'*IDN? reply {reply.strip()!r} is not manufacturer,model,serial,firmware')
    return Identity(*parts)


def identity_problem(identity: Identity) -> str:
    """Why we refuse to drive this instrument ('' when it is one we know)."""
    if identity.manufacturer.upper() != MANUFACTURER or identity.model.upper() not in KNOWN_MODELS:
        return (f'unknown instrument {identity.manufacturer} {identity.model}: '
                f'only {MANUFACTURER} {", ".join(KNOWN_MODELS)} are supported')
    return ''


def parse_error(reply: str) -> Tuple[int, str]:
    """(code, message) of a :SYST:ERR? reply such as `-113,"Undefined header"`; ValueError if malformed."""
    code, separator, message = reply.strip().partition(',')
    if not separator:
        raise ValueError(f':SYST:ERR? reply {reply.strip()!r} is not code,"message"')
    return int(code), message.strip().strip('"')


def setup_commands() -> List[str]:
    """Sent once on connect: clear old errors, outputs off, both outputs into high impedance."""
    return ['*CLS', *off_commands(), f':OUTP{AC_CHANNEL}:IMP INF', f':OUTP{BIAS_CHANNEL}:IMP INF']


def off_commands() -> List[str]:
    return [f':OUTP{AC_CHANNEL} OFF', f':OUTP{BIAS_CHANNEL} OFF']


def on_command(channel: int) -> str:
    return f':OUTP{channel} ON'


def on_commands() -> List[str]:
    return [on_command(channel) for channel in CHANNELS]


def drive_commands(drive: Drive, amplifier_gain: float) -> List[str]:
    """The commands that put drive on the outputs, the settings before on_commands(); ValueError for what the
    generator cannot make."""
    if not drive.enable:
        return off_commands()
    ac_vpp = drive.ac_amplitude_vpp / amplifier_gain
    bias = drive.bias_v / amplifier_gain
    values = (drive.frequency_hz, ac_vpp, bias)
    if not all(math.isfinite(value) for value in values):
        raise ValueError(f'non-finite generator setting {values}')
    if not (0.0 <= ac_vpp <= MAX_VPP_HIGH_Z and abs(bias) <= MAX_ABS_V_HIGH_Z
            and MIN_FREQUENCY_HZ <= drive.frequency_hz <= MAX_SQUARE_HZ):
        raise ValueError(f'beyond the generator: {ac_vpp:.4g} Vpp at {drive.frequency_hz:.4g} Hz, bias {bias:.4g} V')
    return [
        f':SOUR{AC_CHANNEL}:APPL:{FUNCTIONS[drive.waveform]} {drive.frequency_hz:.9g},{ac_vpp:.9g},0,0',
        f':SOUR{BIAS_CHANNEL}:APPL:DC DEF,DEF,{bias:.9g}',
        *on_commands(),
    ]


def device_limits(amplifier_gain: float) -> GateLimits:
    """The most the generator and amplifier can put on the robot, for the gate to tighten to."""
    return GateLimits(max_vpp=MAX_VPP_HIGH_Z * amplifier_gain, max_abs_bias_v=MAX_ABS_V_HIGH_Z * amplifier_gain,
                      min_frequency_hz=MIN_FREQUENCY_HZ, max_frequency_hz=MAX_SQUARE_HZ)


@dataclass(frozen=True)
class ChannelReading:
    """One channel as the instrument reports it (None: it answered DEF)."""
    output: bool
    function: str
    frequency_hz: Optional[float]
    amplitude_vpp: Optional[float]
    offset_v: Optional[float]
    high_z: bool


def readback_queries() -> List[str]:
    """The queries whose replies parse_readback takes, in this order."""
    return [query for channel in CHANNELS
            for query in (f':OUTP{channel}?', f':SOUR{channel}:APPL?', f':OUTP{channel}:IMP?')]


def parse_readback(replies: List[str]) -> Dict[int, ChannelReading]:
    """The channels from the replies to readback_queries(); ValueError for a reply that is not what it should be."""
    if len(replies) != 3 * len(CHANNELS):
        raise ValueError(f'{len(replies)} read-back replies for {3 * len(CHANNELS)} queries')
    readings = {}
    for index, channel in enumerate(CHANNELS):
        output, apply, impedance = replies[3 * index:3 * index + 3]
        function, frequency, amplitude, offset = parse_apply(apply)
        readings[channel] = ChannelReading(parse_on_off(output), function, frequency, amplitude, offset,
                                           parse_impedance(impedance))
    return readings


def parse_on_off(reply: str) -> bool:
    value = reply.strip().upper()
    if value in ('ON', '1'):
        return True
    if value in ('OFF', '0'):
        return False
    raise ValueError(f'output state {reply.strip()!r} is not ON or OFF')


def parse_apply(reply: str):
    """(function, frequency, amplitude, offset) of an :APPL? reply such as "SQU,1.600000E+02,3.000000E+00,0,0"."""
    fields = [field.strip() for field in reply.strip().strip('"').split(',')]
    if len(fields) < 4 or not fields[0]:
        raise ValueError(f':APPL? reply {reply.strip()!r} is not "function,frequency,amplitude,offset[,phase]"')
    numbers = []
    for field in fields[1:4]:
        if field.upper() == 'DEF':
            numbers.append(None)
            continue
        try:
            numbers.append(float(field))
        except ValueError:
            raise ValueError(f':APPL? reply {reply.strip()!r}: {field!r} is not a number') from None
    return (fields[0].upper(), *numbers)


def parse_impedance(reply: str) -> bool:
    """True for high impedance (9.900000E+37, or INF as some firmware spells it)."""
    value = reply.strip().upper()
    if value.startswith('INF') or value.startswith('HIGHZ'):
        return True
    try:
        return float(value) >= HIGH_Z_REPLY_MIN
    except ValueError:
        raise ValueError(f'output impedance {reply.strip()!r} is not a number') from None


def expected_channels(drive: Drive, amplifier_gain: float) -> Dict[int, dict]:
    """What each channel must report for drive: its ChannelReading fields (only those that matter)."""
    if not drive.enable:
        return {channel: {'output': False, 'high_z': True} for channel in CHANNELS}
    return {
        AC_CHANNEL: {'output': True, 'high_z': True, 'function': FUNCTIONS[drive.waveform],
                     'frequency_hz': drive.frequency_hz, 'amplitude_vpp': drive.ac_amplitude_vpp / amplifier_gain,
                     'offset_v': 0.0},
        BIAS_CHANNEL: {'output': True, 'high_z': True, 'function': 'DC', 'offset_v': drive.bias_v / amplifier_gain},
    }


SETTINGS = ('function', 'frequency_hz', 'amplitude_vpp', 'offset_v')  # what drive_commands() sends


def readback_problems(drive: Drive, amplifier_gain: float, readings: Dict[int, ChannelReading],
                      fields=None) -> List[str]:
    """How the instrument's report differs from what drive makes ([] when it agrees); fields: compare only these
    ChannelReading fields (SETTINGS: what was just sent), all by default."""
    problems = []
    for channel, expected in expected_channels(drive, amplifier_gain).items():
        reading = readings[channel]
        for name, wanted in expected.items():
            if fields is not None and name not in fields:
                continue
            got = getattr(reading, name)
            if isinstance(wanted, float):
                agrees = got is not None and abs(got - wanted) <= (
                    READBACK_RELATIVE * abs(wanted) + (READBACK_VOLTS if name != 'frequency_hz' else 1e-6))
            else:
                agrees = got == wanted
            if not agrees:
                problems.append(f'CH{channel} {_describe(name, got)}, applied {_describe(name, wanted)}')
    return problems


def reported_drive(readings: Dict[int, ChannelReading], amplifier_gain: float) -> Drive:
    """The drive the instrument reports it puts out (off unless both outputs are on)."""
    ac, bias = readings[AC_CHANNEL], readings[BIAS_CHANNEL]
    if not (ac.output and bias.output):
        return Drive()
    return Drive(ac_amplitude_vpp=(ac.amplitude_vpp or 0.0) * amplifier_gain, frequency_hz=ac.frequency_hz or 0.0,
                 bias_v=(bias.offset_v or 0.0) * amplifier_gain, waveform=WAVEFORMS.get(ac.function, ac.function),
                 enable=True)


def describe_readings(readings: Dict[int, ChannelReading]) -> str:
    """One line for diagnostics: what each channel reports."""
    parts = []
    for channel, reading in sorted(readings.items()):
        setting = (f'DC {reading.offset_v:.4g} V' if reading.function == 'DC' and reading.offset_v is not None else
                   f'{reading.function} {reading.frequency_hz:.6g} Hz {reading.amplitude_vpp:.4g} Vpp'
                   if None not in (reading.frequency_hz, reading.amplitude_vpp) else reading.function)
        parts.append(f'CH{channel} {"ON" if reading.output else "OFF"} {setting}'
                     f'{"" if reading.high_z else " (not high impedance)"}')
    return '; '.join(parts)


def _describe(name: str, value) -> str:
    if name == 'output':
        return f'output {"ON" if value else "OFF"}'
    if name == 'high_z':
        return 'high impedance' if value else 'not high impedance'
    if name == 'function':
        return f'function {value}'
    unit = {'frequency_hz': 'Hz', 'amplitude_vpp': 'Vpp', 'offset_v': 'V offset'}[name]
    return f'{value:.6g} {unit}' if value is not None else f'DEF {unit}'
