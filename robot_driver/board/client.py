"""The host side of the board protocol over pyserial: handshake, requests with acks, timeouts and retries.

Every request is answered by a frame carrying its seq; a request unanswered within reply_timeout_s is sent
again (same content, new seq) up to `retries` times, then the board counts as lost (DeviceError). The board is
also lost once it has answered nothing for (1 + retries) reply timeouts since the first unanswered request,
whichever requests were tried in between: a request given up for an off does not restart the count, so what
the driver last heard from the board (its `actuation`) is never older than that silence plus a heartbeat. A drive,
heartbeat or status request that would keep the output on is given up, waiting or not, as soon as the link wants
the output off (`off_wanted()`: Superseded, and the off goes out at once); closing the port sends an off first,
unanswered (a board that hears but cannot be heard, a broken reply line, goes off at once instead of at its own
heartbeat timeout; a board that does not take this host's session ignores it). apply()
is called every heartbeat period: it sends SET_DRIVE when the drive changed and HEARTBEAT otherwise, so the
board hears from the host at that period and turns its HV off by itself when the host goes quiet. Both are
answered by OUTPUT, what the board puts out now (its own ramp, the battery's sag): that is what apply() returns.

One owner per board: the port is opened exclusively (a second process on this host cannot open it), and each
client has a session id of its own that the board binds to at HELLO; a board owned by another session refuses
the HELLO and every command, so the first host keeps control.
"""
import secrets
import time
from typing import Optional, Type

import serial

from robot_driver.board import protocol as bp
from robot_driver.hv.devices import (DeviceError, DeviceHeld, DeviceInfo, DeviceRefused, SerialDevice, Superseded,
                                     WaveformUnsupported)
from robot_driver.hv.safety_gate import Drive, GateLimits

READ_SLICE_S = 0.005  # longest single blocking read while waiting for a reply


class BoardClient(SerialDevice):
    ramps_by_itself = True  # the firmware slews every SET_DRIVE (docs/board_protocol.md)

    def __init__(self, port: str, reply_timeout_s=0.1, retries=3, adc_rate_hz=10, status_period_s=0.5):
        super().__init__(port)
        self.reply_timeout_s = reply_timeout_s
        self.retries = retries
        self.adc_rate_hz = adc_rate_hz
        self.status_period_s = status_period_s
        self.decoder = bp.FrameDecoder()
        self.retries_used = 0
        self._unanswered_since: Optional[float] = None  # when the first request since the last reply went out
        self._seq = 0
        self._hello: Optional[bp.HelloReply] = None
        self._sent: Optional[bp.SetDrive] = None
        self._next_status = 0.0
        self._last_sample_seq: Optional[int] = None
        self.samples_lost = 0
        self._bad_frames_reported = 0
        self.session = secrets.randbits(32) or 1  # this host's session: the same across its reconnects

    def connect(self) -> DeviceInfo:
        try:  # exclusive: a second driver on this host cannot open the board's port at all
            self._open(baudrate=115200, timeout=READ_SLICE_S, write_timeout=self.reply_timeout_s, exclusive=True)
        except DeviceError as error:
            if 'exclusively lock' in str(error):
                raise DeviceHeld(f'{self.port} is open in another process (another driver_node for this board?): '
                                  f'{error}') from error
            raise
        self.decoder.restart()
        self._unanswered_since = None
        hello = self._request(bp.Hello(session=self.session), bp.HelloReply)
        if isinstance(hello, bp.Ack) and hello.result == bp.RESULT_NOT_OWNER:
            raise DeviceHeld('board refused HELLO: another host session drives it (another driver_node?); it '
                              'keeps control, this one stays off and retries')
        if isinstance(hello, bp.Ack):
            raise DeviceError(f'board refused HELLO: {bp.RESULT_NAMES.get(hello.result, hello.result)}')
        if hello.protocol_version != bp.PROTOCOL_VERSION:
            raise DeviceError(f'board speaks protocol {hello.protocol_version}, host {bp.PROTOCOL_VERSION}')
        self._hello = hello
        self._last_sample_seq = None
        self.off()
        self._check(self._request(bp.SetAdcStream(self.adc_rate_hz, self.session), bp.Ack), 'SET_ADC_STREAM')
        firmware = f'{hello.firmware_major}.{hello.firmware_minor}.{hello.firmware_patch}'
        return DeviceInfo(
            description=f'board {hello.board_id} firmware {firmware} protocol {hello.protocol_version}',
            limits=GateLimits(max_vpp=hello.max_vpp, max_abs_bias_v=2.0 * hello.max_pad_v,
                              min_frequency_hz=hello.min_frequency_hz, max_frequency_hz=hello.max_frequency_hz),
            details={'board_id': hello.board_id, 'firmware': firmware,
                     'heartbeat_timeout_ms': str(hello.heartbeat_timeout_ms), 'session': f'{self.session:08x}',
                     # the board ramps its output itself at these rates, whatever the host sends
                     'board_slew_vpp_per_s': f'{hello.amplitude_slew_vpp_per_s:g}',
                     'board_pad_slew_v_per_s': f'{hello.pad_slew_v_per_s:g}'})

    def apply(self, drive: Drive) -> Drive:
        """Send drive (or a heartbeat if it is unchanged); return what the board reports it puts out."""
        wanted = self._set_drive(drive)
        if wanted != self._sent:
            self._sent = None  # unknown until acknowledged
            output = self._request(wanted, bp.Output)
            if output.result == bp.RESULT_UNSUPPORTED and wanted.enable:
                raise WaveformUnsupported(drive.waveform, f'board refused SET_DRIVE: it cannot make a '
                                          f'{drive.waveform} wave')
            self._check(output, 'SET_DRIVE')
            self._sent = wanted
        else:
            output = self._request(bp.Heartbeat(self.session), bp.Output)
            self._check(output, 'HEARTBEAT')
        if time.monotonic() >= self._next_status:
            self._next_status = time.monotonic() + self.status_period_s
            self._take_status(self._request(bp.GetStatus(), bp.Status))
        return self._reported(output)

    def off(self) -> None:
        """HV off, sent whatever the last known state (the board may have been reset meanwhile)."""
        self._sent = None
        self._check(self._request(bp.SetDrive(session=self.session), bp.Output), 'SET_DRIVE off')
        self._sent = bp.SetDrive(session=self.session)

    def close(self) -> None:
        """Off (not waiting for the answer), then the port closed."""
        if self._serial is not None:
            self._seq = (self._seq + 1) & 0xFF
            try:
                self._serial.write(bp.encode(bp.SetDrive(session=self.session), self._seq))
            except (serial.SerialException, OSError):
                pass  # gone: nothing hears it
        super().close()

    def _keeps_on(self, message: bp.Message) -> bool:
        """Resending this would keep (or put) the output on: an enabled SET_DRIVE, or the requests that follow
        one (HEARTBEAT, GET_STATUS) while the board may be on."""
        off = bp.SetDrive(session=self.session)
        if isinstance(message, bp.SetDrive):
            return message != off
        return isinstance(message, (bp.Heartbeat, bp.GetStatus)) and self._sent != off

    def _set_drive(self, drive: Drive) -> bp.SetDrive:
        if not drive.enable:
            return bp.SetDrive(session=self.session)
        left, right = bp.pad_voltages(drive.bias_v)
        return bp.SetDrive(ac_amplitude_vpp=drive.ac_amplitude_vpp, frequency_hz=drive.frequency_hz,
                           left_pad_v=left, right_pad_v=right, waveform=bp.WAVEFORM_CODES[drive.waveform],
                           enable=1, session=self.session)

    @staticmethod
    def _reported(output: bp.Output) -> Drive:
        if not output.enable:
            return Drive()
        waveform = next(name for name, code in bp.WAVEFORM_CODES.items() if code == output.waveform)
        return Drive(ac_amplitude_vpp=output.ac_amplitude_vpp, frequency_hz=output.frequency_hz,
                     bias_v=output.left_pad_v - output.right_pad_v, waveform=waveform, enable=True)

    @staticmethod
    def _check(reply, what: str) -> None:
        """Raise unless reply (ACK or OUTPUT) says ok: the session is gone (DeviceError) or the request refused."""
        if reply.result in (bp.RESULT_NOT_READY, bp.RESULT_NOT_OWNER):
            raise DeviceError(f'board answered {what} with "{bp.RESULT_NAMES[reply.result]}": this host\'s session '
                              'is over (the board timed it out or another host owns it); reconnecting')
        if reply.result != bp.RESULT_OK:
            raise DeviceRefused(f'board refused {what}: {bp.RESULT_NAMES.get(reply.result, reply.result)}')

    def _take_status(self, status: bp.Message) -> None:
        if not isinstance(status, bp.Status):
            return
        self._readings.battery_v = status.battery_v
        self._readings.status = {
            'battery_v': f'{status.battery_v:.3f}', 'hv_rail_v': f'{status.hv_rail_v:.1f}',
            'faults': bp.fault_text(status.faults), 'uptime_s': f'{status.uptime_ms / 1000.0:.1f}',
            'board_enable': str(bool(status.enable)),
            'bad_frames': ', '.join(f'{reason} {count}' for reason, count in sorted(self.decoder.errors.items()))
                          or 'none',
            'retries': str(self.retries_used), 'adc_samples_lost': str(self.samples_lost)}
        if status.faults & ~bp.FAULT_REFUSED:
            self._readings.warnings.append('board faults: ' + bp.fault_text(status.faults))
        if self.decoder.bad_frames > self._bad_frames_reported:
            self._bad_frames_reported = self.decoder.bad_frames
            self._readings.warnings.append('garbage on the serial line: bad frames from the board dropped '
                                           '(counts: bad_frames in diagnostics)')

    def _request(self, message: bp.Message, reply_type: Type[bp.Message]):
        if self._serial is None:
            raise DeviceError('not connected')
        name = type(message).__name__
        keeps_on = self._keeps_on(message)
        silence_s = (1 + self.retries) * self.reply_timeout_s
        for attempt in range(1 + self.retries):
            self._seq = (self._seq + 1) & 0xFF
            sent = time.monotonic()
            if self._unanswered_since is None:
                self._unanswered_since = sent
            deadline = min(sent + self.reply_timeout_s, self._unanswered_since + silence_s)
            try:
                self._serial.write(bp.encode(message, self._seq))
                reply = self._wait_reply(self._seq, reply_type, keeps_on, deadline)
            except (serial.SerialException, OSError) as error:
                raise DeviceError(f'{self.port}: {error}') from error
            if reply is not None:
                self._unanswered_since = None
                return reply
            if time.monotonic() >= self._unanswered_since + silence_s:
                break
            if attempt < self.retries:
                self.retries_used += 1
        self._unanswered_since = None  # lost: the count starts again with the next connection
        raise DeviceError(f'{self.port}: no answer to {name} after {attempt + 1} tries of at most '
                          f'{self.reply_timeout_s * 1000:.0f} ms (the board silent for {silence_s * 1000:.0f} ms)')

    def _wait_reply(self, seq: int, reply_type, keeps_on: bool, deadline: float):
        """The reply to seq, or None at the deadline; Superseded as soon as the output must go off while the
        request would keep it on (off is not kept waiting by a reply that may never come). What has arrived is
        read at least once, so a host that was descheduled past the deadline still finds a reply that came."""
        while True:
            if keeps_on and self.off_wanted():
                self._sent = None  # the board may have taken the request or not
                raise Superseded('the output must go off: not waiting for the answer')
            data = self._serial.read(max(1, self._serial.in_waiting))
            for frame in self.decoder.feed(data):
                if isinstance(frame.message, bp.AdcSample):
                    self._take_sample(frame)
                elif frame.seq == seq and isinstance(frame.message, (reply_type, bp.Ack)):
                    return frame.message  # an Ack in place of HELLO_REPLY or STATUS is a refusal
            if time.monotonic() >= deadline:
                return None

    def _take_sample(self, frame: bp.Frame) -> None:
        if self._last_sample_seq is not None:
            self.samples_lost += (frame.seq - self._last_sample_seq - 1) & 0xFF
        self._last_sample_seq = frame.seq
        sample = frame.message
        full_scale = (1 << self._hello.adc_bits) - 1 if self._hello else 4095
        reference = self._hello.adc_reference_v if self._hello else 3.3
        self._readings.adc.append((sample.channel, sample.raw, sample.raw * reference / full_scale))
