"""driver_node: the one high-voltage safety gate between drive_command and the device, as a lifecycle node.

Every drive_command goes through robot_driver.hv.safety_gate; once per control period the gate's output goes to
the device (mode real: board or generator, through robot_driver.hv.device_link) or nowhere (mode sim), and what
the device reports it puts out (sim: the gate's output) is published as `actuation`. The control period is
1 / control_rate; without a device link (sim mode) and with the output off and no command held it is
1 / rest_rate, and a command arriving then is stepped at once. So the watchdog's guarantee is the same at any
pace: an output that is on goes off within command_timeout + one control period of the last command.

Lifecycle (rclpy.lifecycle, the `~/change_state` and `~/get_state` services): unconfigured -> configure
(real mode: the device is connected, its output held off) -> inactive -> activate -> active -> deactivate ->
inactive -> cleanup (device closed) -> unconfigured; shutdown from any of them. High voltage only while
active: commands are ignored in every other state, and `actuation` is published only while active.
`autostart:=true` configures and activates at start (what the scripts set, as nav2's lifecycle manager does).

One driver per robot (robot_driver.hv.ownership): activation is refused, or given up within the first
`discovery_time` seconds after start, when another node publishes on this driver's `actuation`; the first keeps
it. (In real mode the board's session rule also keeps a second driver off the same board.)

E-stop: the `estop` service (std_srvs/Trigger), or `data: true` on the latched `estop_topic` (std_msgs/Bool,
fleet-wide `/estop` by default) from any node, switches every driver listening off at once, in any state;
only `estop_reset` (or `data: false` on the topic) clears it, and the output then stays off until a fresh
drive_command. Output also goes off on SIGINT/SIGTERM and exceptions, on device loss and refusals; after a
reconnect it stays off until a command received after the reconnect.
"""
import math
import sys
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from msg_defs.msg import AdcSample, DriveCommand
from rclpy.duration import Duration
from rclpy.lifecycle import LifecycleNode, TransitionCallbackReturn
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import BatteryState
from std_msgs.msg import Bool
from std_srvs.srv import Trigger

from footpad_robot import diagnostics
from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters, refuse_unless_valid
from robot_driver.hv.device_link import DeviceLink
from robot_driver.backends import open_device
from robot_driver.hv.devices import WaveformUnsupported
from robot_driver.hv.ownership import CLAIMING, CONTESTED, INACTIVE, YIELD, OwnershipClaim
from robot_driver.hv.report_throttle import ReportThrottle
from robot_driver.hv.safety_gate import OFF, Drive, GateLimits, SafetyGate

PARAMETERS = [
    ParameterSpec('mode', 'string', 'sim: publish actuation for sim_node; real: drive a device', read_only=True,
                  choices=('sim', 'real')),
    ParameterSpec('device', 'string', 'device in real mode: the untethered board (serial) or a waveform generator '
                  '(SCPI)', read_only=True, choices=('board', 'generator')),
    ParameterSpec('port', 'string', 'the device: board: pyserial URL (/dev/ttyUSB0, socket://127.0.0.1:5555, '
                  'loop://); generator: VISA resource string (USB0::0x1AB1::0x0642::<serial>::INSTR, '
                  'TCPIP0::<host>::INSTR, TCPIP0::<host>::5555::SOCKET, ASRL/dev/ttyUSB0::INSTR) or pyserial URL',
                  read_only=True),
    ParameterSpec('command_timeout', 'double', 'drive_command age after which output goes off [s]', read_only=True,
                  range=(0.01, 5.0)),
    ParameterSpec('control_rate', 'double', 'gate steps and actuation messages per second [Hz]', read_only=True,
                  range=(5.0, 500.0)),
    ParameterSpec('rest_rate', 'double', 'without a device link (sim mode, or not configured): gate steps and '
                  'actuation messages per second while the output is off and no command is held; a command is '
                  'stepped at once and control_rate resumes [Hz]', read_only=True, range=(0.1, 500.0)),
    ParameterSpec('max_vpp', 'double', 'hard limit: AC amplitude [Vpp]; more is clamped', read_only=True,
                  range=(1.0, 500.0)),
    ParameterSpec('max_abs_bias_v', 'double', 'hard limit: |footpad bias| [V]; more is clamped', read_only=True,
                  range=(1.0, 250.0)),
    ParameterSpec('min_frequency_hz', 'double', 'hard limit: lowest drive frequency [Hz]; less is clamped',
                  read_only=True, range=(1.0, 1000.0)),
    ParameterSpec('max_frequency_hz', 'double', 'hard limit: highest drive frequency [Hz]; more is clamped',
                  read_only=True, range=(1.0, 1000.0)),
    ParameterSpec('amplitude_slew_vpp_per_s', 'double', 'fastest change of the AC amplitude [Vpp/s]',
                  read_only=True, range=(1.0, 100000.0)),
    ParameterSpec('bias_slew_v_per_s', 'double', 'fastest change of the footpad bias [V/s]', read_only=True,
                  range=(1.0, 100000.0)),
    ParameterSpec('amplifier_gain', 'double', 'generator mode: HV amplifier gain [V/V]', read_only=True,
                  range=(1.0, 10000.0)),
    ParameterSpec('guard_timeout', 'double', 'generator: the guard process switches the outputs off when the '
                  'driver is silent this long [s] (at once when the driver dies)', read_only=True, range=(0.05, 5.0)),
    ParameterSpec('device_timeout', 'double', 'wait for one device reply [s]', read_only=True, range=(0.005, 5.0)),
    ParameterSpec('device_retries', 'int', 'board: resends of an unanswered request before the board counts '
                  'as lost', read_only=True, range=(0, 10)),
    ParameterSpec('heartbeat_period', 'double', 'longest gap between two messages to the device [s] (the board '
                  'turns HV off after its own heartbeat timeout)', read_only=True, range=(0.01, 1.0)),
    ParameterSpec('reconnect_backoff_initial', 'double', 'first wait before reconnecting to a lost device [s]',
                  read_only=True, range=(0.01, 10.0)),
    ParameterSpec('reconnect_backoff_max', 'double', 'longest wait between reconnect attempts [s]', read_only=True,
                  range=(0.01, 60.0)),
    ParameterSpec('adc_rate', 'int', 'board: ADC samples per second to stream on adc (0: none) [Hz]',
                  read_only=True, range=(0, 1000)),
    ParameterSpec('status_period', 'double', 'board: battery and fault status read every [s]', read_only=True,
                  range=(0.05, 60.0)),
    ParameterSpec('diagnostics_period', 'double', 'diagnostics published every [s]', read_only=True,
                  range=(0.1, 60.0)),
    ParameterSpec('autostart', 'bool', 'configure and activate at start (the scripts set it); false: wait in '
                  'unconfigured for the lifecycle services', read_only=True),
    ParameterSpec('discovery_time', 'double', 'how long DDS discovery may take: until this long after start an '
                  'active driver publishes nothing and keeps its output off while it looks for another driver on '
                  'its actuation topic [s]', read_only=True, range=(0.0, 30.0)),
    ParameterSpec('estop_topic', 'string', 'latched e-stop topic (std_msgs/Bool; absolute: one for the whole '
                  'fleet)', read_only=True),
]

BATTERY_DESIGN_CAPACITY_AH = 0.040  # the untethered board's Li-po (Section 8)
REPORT_MIN_INTERVAL_S = 1.0  # a problem of one kind but a new text is logged at most this often
REPORT_REPEAT_S = 10.0  # the same problem, still going on, is logged again after this
DEVICE_OFF_WAIT_S = 0.5  # deactivate waits this long at most for the device to report its output off
# Latched: a driver started after the e-stop still gets it from every live publisher.
ESTOP_LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
# ... and a volatile reader besides, so a node publishing with the default QoS (volatile) reaches it too.
ESTOP_LIVE = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)


class DriverNode(LifecycleNode):
    def __init__(self, **node_options):
        """node_options: rclpy Node keyword arguments (namespace, context, cli_args, ...), for a host process."""
        super().__init__('driver_node', **node_options)
        p = self.parameters = declare_parameters(self, PARAMETERS)
        self.add_on_set_parameters_callback(refuse_unless_valid(PARAMETERS))
        self.gate = SafetyGate(GateLimits(
            max_vpp=p['max_vpp'], max_abs_bias_v=p['max_abs_bias_v'], min_frequency_hz=p['min_frequency_hz'],
            max_frequency_hz=p['max_frequency_hz'], amplitude_slew_vpp_per_s=p['amplitude_slew_vpp_per_s'],
            bias_slew_v_per_s=p['bias_slew_v_per_s'], command_timeout_s=p['command_timeout'],
            control_period_s=1.0 / p['control_rate']))
        self.actuation_topic = self.resolve_topic_name('actuation')
        self.actuation_pub = None  # exists only while active: the graph shows who drives this robot
        self.diagnostics_pub = self.create_publisher(DiagnosticArray, diagnostics.TOPIC, diagnostics.QUEUE_DEPTH)
        self.create_subscription(DriveCommand, 'drive_command', self.on_drive_command, 10)
        self.estop_pub = self.create_publisher(Bool, p['estop_topic'], ESTOP_LATCHED)
        # A volatile publisher (any node's default QoS) cannot serve the latched reader; the live one hears it, so
        # the latched reader's "incompatible QoS" warning is no news.
        self.create_subscription(Bool, p['estop_topic'], self.on_estop_message, ESTOP_LATCHED,
                                 event_callbacks=SubscriptionEventCallbacks(incompatible_qos=lambda event: None))
        self.create_subscription(Bool, p['estop_topic'], self.on_estop_message, ESTOP_LIVE)
        self.create_service(Trigger, 'estop', self.on_estop_service)
        self.create_service(Trigger, 'estop_reset', self.on_estop_reset_service)
        self.estop_engaged = False
        # The source time [ns, system clock] of the newest e-stop news acted on: a latched publisher replays its
        # last sample to every reader that discovers it, however old, so only newer news counts.
        self.estop_news_ns = 0
        self.claim = OwnershipClaim(p['discovery_time'], time.monotonic())
        self.ownership = ''  # what the last look at the graph found, for diagnostics ('' : nothing to say)
        self.yielding = False
        self.device_held = False  # the device's last answer: it is another driver's (its lock, its session)
        self.device_was_ours = False  # connected at least once: a later hold (a VISA client's lock, a port
        #                               opened by a terminal) is a fault to wait out, not a reason to yield
        self.link = None
        self.adc_pub = self.battery_pub = None
        self.epoch = -1
        self.device_state = (DiagnosticStatus.OK, 'sim mode: no device, actuation goes to the simulator')
        self.device_values = {}
        self.refusals_reported = 0
        self.reports = ReportThrottle(REPORT_MIN_INTERVAL_S, REPORT_REPEAT_S)
        self.control_timer = self.create_timer(1.0 / p['rest_rate'], self.on_control_period)
        self.create_timer(p['diagnostics_period'], self.publish_diagnostics)
        if p['autostart']:
            self.autostart_timer = self.create_timer(0.0, self.on_autostart)
        where = f'{p["device"]} on {p["port"]}' if p['mode'] == 'real' else 'the simulator'
        self.get_logger().info(
            f'driver_node started: mode {p["mode"]}, output to {where}, limits {self.gate.limits}; '
            + ('autostart: configuring and activating' if p['autostart'] else
               'unconfigured: high voltage only once configured and activated (lifecycle services, or '
               'autostart:=true)'))

    # lifecycle

    @property
    def state(self) -> str:
        return self._state_machine.current_state[1]

    def on_autostart(self) -> None:
        # One shot. Cancelled first: an events executor may have this zero-period timer due again already.
        self.autostart_timer.cancel()
        self.destroy_timer(self.autostart_timer)
        if self.state == 'unconfigured' and self.trigger_configure() == TransitionCallbackReturn.SUCCESS:
            self.trigger_activate()

    def on_configure(self, state) -> TransitionCallbackReturn:
        p = self.parameters
        if p['mode'] == 'real':
            self.adc_pub = self.create_publisher(AdcSample, 'adc', 50)
            self.battery_pub = self.create_publisher(BatteryState, 'battery', 10)
            self.device_state = (DiagnosticStatus.ERROR, f'connecting to {p["device"]} on {p["port"]}')
            self.link = DeviceLink(open_device(p['device'], p['port'], p), p['heartbeat_period'],
                                   p['reconnect_backoff_initial'], p['reconnect_backoff_max'], slew=self.gate.limits)
            self.link.start()
            self.pace()  # the link's events come through the control period
        self.get_logger().info('configured: inactive, output off')
        return TransitionCallbackReturn.SUCCESS

    def on_activate(self, state) -> TransitionCallbackReturn:
        others = self.count_publishers(self.actuation_topic)
        if not self.claim.activate(others):
            self.ownership = (f'refused to activate: {self.other_drivers()} already publish on '
                              f'{self.actuation_topic}; that driver keeps the robot')
            self.get_logger().error(self.ownership + '; this one stays inactive (standby). Stop the other, then '
                                    'activate this one.')
            self.publish_diagnostics()
            return TransitionCallbackReturn.FAILURE
        self.gate.require_fresh_command('activated')
        self.ownership = ''
        self.yielding = False
        self.actuation_pub = self.create_publisher(DriveCommand, 'actuation', 10)
        self.pace()  # a claim is being made: the graph is looked at every control period from now
        if self.claim.discovering(time.monotonic()):
            self.get_logger().info(f'active: drive_command accepted once discovery is over ({self.claim.discovery_s:g} '
                                   f's after start) and no other driver publishes on {self.actuation_topic}')
        else:
            self.get_logger().info(f'active: no other driver publishes on {self.actuation_topic}; '
                                   'drive_command accepted')
        return TransitionCallbackReturn.SUCCESS

    def on_deactivate(self, state) -> TransitionCallbackReturn:
        self.go_inactive('deactivated')
        self.get_logger().info('inactive: output off' + (' (standby)' if self.yielding else ''))
        return TransitionCallbackReturn.SUCCESS

    def on_cleanup(self, state) -> TransitionCallbackReturn:
        self.close_device()
        self.get_logger().info('cleaned up: unconfigured, device closed')
        return TransitionCallbackReturn.SUCCESS

    def on_shutdown(self, state=None):
        """Lifecycle shutdown (state given), or the process ending (node_runner calls it without a state, on
        SIGINT, SIGTERM or an exception): output off, tell the device and the simulator."""
        if state is None:
            if self.state in ('unconfigured', 'inactive', 'active'):
                try:
                    self.trigger_shutdown()
                except Exception:  # the state machine is mid-transition: switch off by hand below
                    pass
            self.switch_off_for_good()
            return None
        self.switch_off_for_good()
        return TransitionCallbackReturn.SUCCESS

    def on_error(self, state) -> TransitionCallbackReturn:
        self.go_inactive('error')
        self.close_device()
        self.get_logger().error('error in a lifecycle transition: output off, device closed, unconfigured')
        return TransitionCallbackReturn.SUCCESS

    def go_inactive(self, reason: str) -> None:
        """Output off at once (device and simulator), then stop publishing actuation."""
        self.claim.deactivate()
        self.gate.require_fresh_command(reason)
        self.switch_device_off()
        if self.actuation_pub is not None:
            if not self.yielding:  # a driver in standby never said anything: its off would cut the owner's output
                self.publish_actuation(OFF)
                self.actuation_pub.wait_for_all_acked(Duration(seconds=0.1))
            self.destroy_publisher(self.actuation_pub)
            self.actuation_pub = None

    def switch_device_off(self) -> None:
        """Tell the link thread to apply OFF now and wait (briefly) until the device reports it."""
        if self.link is None:
            return
        self.link.set_target(OFF, self.epoch, -math.inf)
        deadline = time.monotonic() + DEVICE_OFF_WAIT_S
        while self.link.connected and self.link.applied.enable and time.monotonic() < deadline:
            time.sleep(0.002)

    def close_device(self) -> None:
        if self.link is not None:
            self.link.stop()
            self.link = None
            self.device_state = (DiagnosticStatus.OK, 'unconfigured: device closed')
        for publisher in (self.adc_pub, self.battery_pub):
            if publisher is not None:
                self.destroy_publisher(publisher)
        self.adc_pub = self.battery_pub = None

    def switch_off_for_good(self) -> None:
        if self.state == 'finalized' and self.link is None and self.actuation_pub is None:
            return  # done already (the lifecycle shutdown ran before the process's own)
        self.go_inactive('shutting down')
        self.close_device()
        self.device_state = (DiagnosticStatus.WARN, 'stopped: output off')
        self.publish_diagnostics()
        self.get_logger().info('driver_node stopped: output off')

    # ownership

    def other_drivers(self) -> str:
        names = sorted({f'{info.node_namespace.rstrip("/")}/{info.node_name}'
                        for info in self.get_publishers_info_by_topic(self.actuation_topic)})
        return ', '.join(names) or 'another node'

    def check_ownership(self, now: float) -> str:
        if self.actuation_pub is None:
            return INACTIVE
        others = self.count_publishers(self.actuation_topic) - 1
        held_elsewhere = self.device_held and not self.device_was_ours
        verdict = self.claim.verdict(now, others, held_elsewhere)
        if verdict == YIELD:
            held = ' and the device is another driver\'s' if held_elsewhere else ''
            self.ownership = (f'standby: {self.other_drivers()} publish on {self.actuation_topic} too{held}; the '
                              'first keeps the robot')
            self.get_logger().error(f'{self.ownership}. This driver goes inactive with its output off; stop the '
                                    'other and activate this one to drive from here.')
            self.yielding = True
            self.trigger_deactivate()
            self.publish_diagnostics()
        elif verdict == CONTESTED:
            text = (f'another publisher on {self.actuation_topic} ({self.other_drivers()}); this driver was '
                    'first and keeps the robot')
            if text != self.ownership:
                self.get_logger().error(text)
                self.ownership = text
                self.publish_diagnostics()
        elif self.ownership:
            self.get_logger().info(f'{self.actuation_topic}: no other publisher any more')
            self.ownership = ''
        return verdict

    # e-stop

    def on_estop_message(self, message: Bool, info) -> None:
        """Newest news wins: a `data: false` published before the e-stop this driver acted on (a latched
        publisher's history, delivered when it is discovered late) must not reset it, nor make this driver
        republish the reset to the fleet. (Across machines this trusts their clocks to agree.)"""
        if info['source_timestamp'] <= self.estop_news_ns:
            return  # older than what this driver acted on, or the same sample through its other reader
        self.estop_news_ns = info['source_timestamp']
        if message.data:
            self.engage_estop(f'{self.parameters["estop_topic"]} (data: true)')
        else:
            self.reset_estop(f'{self.parameters["estop_topic"]} (data: false)')

    def on_estop_service(self, request, response):
        self.estop_news_ns = max(self.estop_news_ns, time.time_ns())
        self.engage_estop(f'{self.get_fully_qualified_name()}/estop service')
        response.success = True
        response.message = (f'e-stop engaged: every driver on {self.parameters["estop_topic"]} is off until '
                            'estop_reset')
        return response

    def on_estop_reset_service(self, request, response):
        self.estop_news_ns = max(self.estop_news_ns, time.time_ns())
        self.reset_estop(f'{self.get_fully_qualified_name()}/estop_reset service')
        response.success = True
        response.message = 'e-stop reset: output stays off until a fresh drive_command'
        return response

    def engage_estop(self, source: str) -> None:
        if self.estop_engaged:
            return
        self.estop_engaged = True
        self.gate.require_fresh_command('e-stop')
        self.switch_device_off_now()
        self.estop_pub.publish(Bool(data=True))  # latched: drivers started later stop too
        self.get_logger().error(f'E-STOP engaged by {source}: output off; only estop_reset (or data: false on '
                                f'{self.parameters["estop_topic"]}) clears it')
        self.publish_diagnostics()

    def reset_estop(self, source: str) -> None:
        if not self.estop_engaged:
            return
        self.estop_engaged = False
        self.gate.require_fresh_command('e-stop reset')
        self.estop_pub.publish(Bool(data=False))
        self.get_logger().warning(f'e-stop reset by {source}: output off until a fresh drive_command')
        self.publish_diagnostics()

    def switch_device_off_now(self) -> None:
        """Off without waiting for the next control period: the device and the simulator are told at once (a
        driver in standby never said anything: its off would cut the owner's output). Also the first thing a
        process stop does (footpad_robot.node_runner), before the orderly shutdown."""
        if self.link is not None:
            self.link.set_target(OFF, self.epoch, -math.inf)
        if self.actuation_pub is not None and not self.yielding and not self.claim.discovering(time.monotonic()):
            self.publish_actuation(OFF)

    # commands and the control period

    def accepting(self) -> bool:
        return (self.actuation_pub is not None and not self.estop_engaged
                and not self.claim.discovering(time.monotonic()))

    def on_drive_command(self, message: DriveCommand) -> None:
        now = time.monotonic()
        if not self.accepting():
            if message.enable and self.actuation_pub is not None and not self.estop_engaged:
                if self.reports.should_report('ignored', 'discovering', now):  # the normal start: no warning
                    self.get_logger().info('drive_command ignored until discovery is over (discovery_time '
                                           f'{self.claim.discovery_s:g} s after start): output off')
            elif message.enable:
                why = 'e-stop engaged' if self.estop_engaged else f'driver {self.state} (activate it to drive)'
                if self.reports.should_report('ignored', why, now):
                    self.get_logger().warning(f'drive_command ignored: {why}; output off')
            return
        drive = Drive(ac_amplitude_vpp=message.ac_amplitude_vpp, frequency_hz=message.frequency_hz,
                      bias_v=message.bias_v, waveform=message.waveform, enable=message.enable)
        clamped_before = self.gate.counters['clamped']
        accepted = self.gate.command(drive, now)
        if not accepted:
            if self.reports.should_report('refused', self.gate.last_problem, now):
                self.get_logger().warning(f'drive_command {self.gate.last_problem}; output off (repeats of this '
                                          f'are counted in diagnostics, logged every {REPORT_REPEAT_S:.0f} s)')
                self.publish_diagnostics()  # a refusal is news at once, not at the next period
        elif (self.gate.counters['clamped'] > clamped_before
              and self.reports.should_report('clamped', self.gate.last_problem, now)):
            self.get_logger().warning(f'drive_command {self.gate.last_problem} to the limits')
        if accepted and drive.enable and self.control_timer.timer_period_ns != self.period_ns('control_rate'):
            self.on_control_period()  # from rest: this command's first step now, then control_rate

    def on_control_period(self) -> None:
        now = time.monotonic()
        if self.link is not None:
            self.take_link_events()
        verdict = self.check_ownership(now)
        output = self.gate.step(now)  # OFF unless a command was accepted since the last forced off
        if self.link is None:
            applied = output
        else:
            self.link.set_target(output, self.epoch, self.gate.output_expiry)
            applied = self.link.applied if self.link.connected else OFF
        if self.actuation_pub is not None and verdict not in (CLAIMING, YIELD, INACTIVE):
            self.publish_actuation(applied)
        self.pace()

    def period_ns(self, rate: str) -> int:
        return round(1e9 / self.parameters[rate])

    def resting(self) -> bool:
        """No device link to serve, nothing for the gate to do and no claim on the robot being made: the control
        period may run at rest_rate. While claiming, the graph is looked at every control period, so an older
        driver discovered late in the discovery time is still seen within it (at 1 Hz a driver discovered 2-3 s
        after start was first seen after the window, and the newcomer took itself for the owner)."""
        claiming = self.actuation_pub is not None and self.claim.active and self.claim.discovering(time.monotonic())
        return self.link is None and self.gate.idle and not claiming

    def pace(self) -> None:
        """The control period: control_rate while a command is held, the output is on or a device is linked (its
        events and readings come through the control period); rest_rate otherwise."""
        period_ns = self.period_ns('rest_rate' if self.resting() else 'control_rate')
        if self.control_timer.timer_period_ns != period_ns:
            self.control_timer.timer_period_ns = period_ns
            self.control_timer.reset()  # the new period counts from now (and an events executor hears of it)

    def take_link_events(self) -> None:
        log = self.get_logger()
        while not self.link.events.empty():
            event = self.link.events.get_nowait()
            if event.kind == 'readings':
                self.take_readings(event.data)
                continue
            self.epoch = event.epoch
            self.device_held = event.kind == 'held'
            self.device_was_ours = self.device_was_ours or event.kind == 'connected'
            news = True  # a change of connection is always reported; a repeated refusal or failure only now and then
            if event.kind == 'connected':
                self.gate.require_fresh_command('device connected')
                self.gate.tighten(event.data.limits)
                self.device_state = (DiagnosticStatus.OK, f'connected: {event.data.description}')
                self.device_values.update(event.data.details)
                log.info(f'{self.device_state[1]}; output off until a fresh drive_command; '
                         f'limits now {self.gate.limits}')
            elif event.kind == 'refused':
                self.gate.require_fresh_command('device refused')
                then = 'output off until a fresh drive_command'
                if isinstance(event.data, WaveformUnsupported):
                    self.gate.forbid_waveform(event.data.waveform)
                    then = f'output off; {event.data.waveform} commands are refused from now on'
                self.device_state = (DiagnosticStatus.WARN, f'refused: {event.data}')
                news = self.reports.should_report('device refused', str(event.data), time.monotonic())
                if news:
                    log.warning(f'device {event.data}; {then}')
            else:  # lost, outside_change, connect_failed, held
                self.gate.require_fresh_command('device lost')
                self.device_state = (DiagnosticStatus.ERROR, f'{event.kind.replace("_", " ")}: {event.data}')
                news = event.kind in ('lost', 'outside_change') or self.reports.should_report(
                    event.kind, str(event.data), time.monotonic())
                if news:
                    log.error(f'device {self.device_state[1]}; output off, retrying')
            if news:
                self.publish_diagnostics()

    def take_readings(self, readings) -> None:
        stamp = self.get_clock().now().to_msg()
        for channel, raw, voltage in readings.adc:
            sample = AdcSample(channel=channel, raw=raw, voltage_v=float(voltage))
            sample.header.stamp = stamp
            sample.header.frame_id = 'base_link'
            self.adc_pub.publish(sample)
        if readings.battery_v is not None:
            # ROS convention: NaN for what is not measured (the board reads its voltage only)
            battery = BatteryState(voltage=float(readings.battery_v), present=True,
                                   design_capacity=BATTERY_DESIGN_CAPACITY_AH, percentage=math.nan,
                                   current=math.nan, charge=math.nan, capacity=math.nan, temperature=math.nan,
                                   power_supply_technology=BatteryState.POWER_SUPPLY_TECHNOLOGY_LIPO)
            battery.header.stamp = stamp
            battery.header.frame_id = 'base_link'
            self.battery_pub.publish(battery)
        self.device_values.update(readings.status)
        for warning in readings.warnings:
            if self.reports.should_report(warning, warning, time.monotonic()):
                self.get_logger().warning(warning)

    def publish_actuation(self, drive: Drive) -> None:
        message = DriveCommand(ac_amplitude_vpp=float(drive.ac_amplitude_vpp), frequency_hz=float(drive.frequency_hz),
                               bias_v=float(drive.bias_v), waveform=drive.waveform, enable=bool(drive.enable))
        message.header.stamp = self.get_clock().now().to_msg()
        message.header.frame_id = 'base_link'
        self.actuation_pub.publish(message)

    def publish_diagnostics(self) -> None:
        counters = self.gate.counters
        fresh_refusals = counters['refused'] > self.refusals_reported
        self.refusals_reported = counters['refused']
        output = self.gate.output
        if self.estop_engaged:
            gate_level, message = DiagnosticStatus.ERROR, 'E-STOP engaged: output off until estop_reset'
        elif self.ownership:
            gate_level, message = DiagnosticStatus.ERROR, self.ownership
        elif fresh_refusals:
            gate_level, message = DiagnosticStatus.WARN, self.gate.last_problem
        elif self.state != 'active':
            gate_level, message = DiagnosticStatus.OK, f'{self.state}: output off (activate to drive)'
        else:
            gate_level, message = DiagnosticStatus.OK, 'output on' if output.enable else 'output off'
        gate = DiagnosticStatus(
            level=gate_level, name=diagnostics.status_name(self, 'safety gate'), hardware_id=self.parameters['mode'],
            message=message,
            values=[KeyValue(key=key, value=str(value)) for key, value in (
                ('lifecycle', self.state), ('estop', self.estop_engaged),
                ('commands', counters['commands']), ('refused', counters['refused']),
                ('clamped', counters['clamped']), ('watchdog_trips', counters['watchdog_trips']),
                ('forced_off', counters['forced_off']), ('last_problem', self.gate.last_problem),
                ('output_vpp', f'{output.ac_amplitude_vpp:.1f}'), ('output_bias_v', f'{output.bias_v:.1f}'))])
        level, text = self.device_state
        device = DiagnosticStatus(
            level=level, name=diagnostics.status_name(self, 'device'), message=text,
            hardware_id=self.parameters['port'] if self.link else 'sim',
            values=[KeyValue(key=key, value=value) for key, value in sorted(self.device_values.items())])
        if self.link is not None:
            device.values += [KeyValue(key='connects', value=str(self.link.connects)),
                              KeyValue(key='applied_enable', value=str(self.link.applied.enable))]
        array = DiagnosticArray(status=[gate, device])
        array.header.stamp = self.get_clock().now().to_msg()
        self.diagnostics_pub.publish(array)


def main(args=None) -> int:
    return run_node(DriverNode, args)


if __name__ == '__main__':
    sys.exit(main())
