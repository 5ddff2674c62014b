"""gas_sensor_node: MiCS-5524 readings on `gas` (msg_defs/GasReading) at `rate`, and `diagnostics`.

Where the divider voltage comes from:
- mode=sim: a simulated sensor (robot_driver.gas.sensor_model) breathing the gas world (robot_sim.gas_world:
  the turbulent filament plume by default, or the closed-form plume) at the robot's pose from `odom`. It is
  warmed up and calibrated in clean air, as the paper's sensor was "calibrated before usage"; then it samples
  the plume. World time is seconds since this node started.
  With plume_view_rate > 0 it also publishes the world it samples (its concentration at the sensor's height
  over plume_view_area, footpad_robot.plume_markers) on `plume` (visualization_msgs/MarkerArray).
- mode=real, source=serial: its own pyserial port, lines of the $MICS protocol (docs/gas_sensor.md).
- mode=real, source=board: `adc` (msg_defs/AdcSample, channel adc_channel) that driver_node streams from the
  untethered board.
Each tick publishes one reading from the samples received since the last (their mean voltage; a window
with any sample at a rail or not a number is a fault reading, never averaged into an OK one). Readings
during heater warm-up (timed from node start, when the heater is assumed powered) or R0 calibration, at a
rail voltage, or from unreadable input are published with their status and concentration NaN; the node
keeps running. The service `calibrate` (std_srvs/Trigger) takes R0 afresh from clean air.
"""
import dataclasses
import math
import sys
import time

import serial
from geometry_msgs.msg import Point
from msg_defs.msg import AdcSample, GasReading
from nav_msgs.msg import Odometry
from rclpy.node import Node
from std_srvs.srv import Trigger
from visualization_msgs.msg import MarkerArray

from footpad_robot import diagnostics
from footpad_robot.diagnostics import DiagnosticsPublisher
from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters, refuse_unless_valid
from footpad_robot.paths import resolve_config_file
from footpad_robot.plume_markers import plume_grid, plume_marker
from robot_driver.gas.line_protocol import LineError, LineFramer, SequenceTracker
from robot_driver.gas.sensor_model import Readout, SimulatedSensor, Status, load_sensor_config
from robot_sim.gas_world import load_world

GASES = ('ethanol', 'co', 'h2', 'nh3', 'ch4')
DIAGNOSTICS_PERIOD_S = 1.0
LOG_THROTTLE_S = 5.0

PARAMETERS = [
    ParameterSpec('mode', 'string', 'sim: sample the plume world at odom; real: read a sensor', read_only=True, choices=('sim', 'real')),
    ParameterSpec('source', 'string', 'real mode: serial (own port, $MICS lines) or board (adc from driver_node)',
                  read_only=True, choices=('serial', 'board')),
    ParameterSpec('rate', 'double', 'gas publish rate [Hz]', read_only=True, range=(0.1, 100.0)),
    ParameterSpec('gas', 'string', 'gas the concentration is computed for', read_only=True, choices=GASES),
    ParameterSpec('sensor_config', 'string', 'sensor file: config/gas/<name>.yaml or a path', read_only=True),
    ParameterSpec('warmup_s', 'double', 'heater warm-up after start before readings count [s]', read_only=True, range=(0.0, 3600.0)),
    ParameterSpec('calibration_s', 'double', 'clean-air averaging time for R0 [s]', read_only=True, range=(0.1, 600.0)),
    ParameterSpec('r0_ohm', 'double', 'clean-air resistance from an earlier calibration; 0: calibrate after warm-up [Ohm]',
                  read_only=True, range=(0.0, 1.0e8)),
    ParameterSpec('world', 'string', 'sim: gas world (closed-form or filament plume), config/worlds/<name>.yaml or a path',
                  read_only=True),
    ParameterSpec('world_seed', 'int', "sim: the filament world's realization (-1: the world file's seed)", read_only=True,
                  range=(-1, 2 ** 31 - 1)),
    ParameterSpec('sensor_height_m', 'double', 'sim: height of the sensor above the floor [m]', read_only=True, range=(0.0, 0.1)),
    ParameterSpec('seed', 'int', 'sim: noise seed (-1: a new one each run)', read_only=True, range=(-1, 2 ** 31 - 1)),
    ParameterSpec('port', 'string', 'serial: pyserial URL (/dev/ttyUSB0, socket://host:port, loop://)', read_only=True),
    ParameterSpec('baudrate', 'int', 'serial: baud rate', read_only=True, range=(1200, 4000000)),
    ParameterSpec('reconnect_s', 'double', 'serial: wait between attempts to open the port [s]', read_only=True, range=(0.1, 60.0)),
    ParameterSpec('adc_channel', 'int', 'board: ADC channel the sensor is wired to', read_only=True, range=(0, 255)),
    ParameterSpec('plume_view_rate', 'double', 'sim: plume views (the world at the sensor height) on `plume` per '
                  'second, for RViz and Foxglove; 0: none [Hz]', read_only=True, range=(0.0, 10.0)),
    ParameterSpec('plume_view_area', 'double[]', 'sim: the area the plume view covers, [xmin, xmax, ymin, ymax] in '
                  'odom [m]', read_only=True),
    ParameterSpec('plume_view_cell_m', 'double', 'sim: the plume view\'s cell size [m]', read_only=True,
                  range=(0.001, 0.1)),
    ParameterSpec('plume_view_floor_ppm', 'double', 'sim: the plume view leaves out cells below this [ppm]',
                  read_only=True, range=(1e-6, 1e6)),
    ParameterSpec('stale_s', 'double', 'no sample (real) or odom (sim) for this long: reported [s]', read_only=True, range=(0.05, 60.0)),
]


class GasSensorNode(Node):
    def __init__(self, **node_options):
        """node_options: rclpy Node keyword arguments (namespace, context, cli_args, ...), for a host process."""
        super().__init__('gas_sensor_node', **node_options)
        self.p = declare_parameters(self, PARAMETERS)
        self.add_on_set_parameters_callback(refuse_unless_valid(PARAMETERS))
        p = self.p
        self.sensor = load_sensor_config(resolve_config_file(p['sensor_config'], 'gas'))
        self.readout = Readout(self.sensor, p['gas'], p['warmup_s'], p['calibration_s'], p['r0_ohm'] or None)
        self.started = time.monotonic()
        self.pending_voltages = []  # samples received since the last tick
        self.pending_errors = []
        self.last_sample_time = None
        self.last = None  # the last Reading published
        self.counts = {status.name: 0 for status in Status}
        self.hardware = 'sim'

        self.gas_pub = self.create_publisher(GasReading, 'gas', 10)
        self.create_service(Trigger, 'calibrate', self.on_calibrate)
        if p['mode'] == 'sim':
            self.setup_sim()
        elif p['source'] == 'serial':
            self.setup_serial()
        else:
            self.hardware = f'board adc channel {p["adc_channel"]}'
            self.create_subscription(AdcSample, 'adc', self.on_adc, 50)
        self.diagnostics = DiagnosticsPublisher(self, self.hardware)
        self.tick_time = time.monotonic()
        self.create_timer(1.0 / p['rate'], self.on_tick)
        self.create_timer(DIAGNOSTICS_PERIOD_S, self.publish_diagnostics)
        where = self.hardware if p['mode'] == 'real' else f'sim, world {p["world"]}'
        self.get_logger().info(
            f'gas_sensor_node started: {p["gas"]} at {p["rate"]:g} Hz from {where}; warm-up {p["warmup_s"]:g} s, '
            + (f'R0 {p["r0_ohm"]:.0f} Ohm' if p['r0_ohm'] else f'then R0 from {p["calibration_s"]:g} s of clean air'))

    # --- sources -------------------------------------------------------------------------------------------
    def setup_sim(self):
        p = self.p
        self.world = load_world(resolve_config_file(p['world'], 'worlds'), None if p['world_seed'] < 0 else p['world_seed'])
        self.simulated = SimulatedSensor(self.sensor, p['gas'], p['warmup_s'], None if p['seed'] < 0 else p['seed'])
        self.pose = None  # (x, y) from odom
        self.pose_time = None
        self.create_subscription(Odometry, 'odom', self.on_odom, 10)
        self.odom_frame = 'odom'  # the frame the world is in: the one odom's positions are in
        if p['plume_view_rate'] > 0:
            self.plume_cells = plume_grid(p['plume_view_area'], p['plume_view_cell_m'])
            self.plume_pub = self.create_publisher(MarkerArray, 'plume', 1)
            self.create_timer(1.0 / p['plume_view_rate'], self.publish_plume_view)

    def on_odom(self, msg: Odometry):
        position: Point = msg.pose.pose.position
        if math.isfinite(position.x) and math.isfinite(position.y):
            self.pose, self.pose_time = (position.x, position.y), time.monotonic()
            self.odom_frame = msg.header.frame_id or self.odom_frame
        else:
            self.get_logger().warn('odom with a non-finite position ignored', throttle_duration_sec=LOG_THROTTLE_S)

    def sample_sim(self, now, dt):
        """One simulated sample: clean air until calibrated, then the plume at the robot."""
        in_clean_air = now - self.started < self.p['warmup_s'] or self.readout.calibrating
        fresh = self.pose_time is not None and now - self.pose_time <= self.p['stale_s']
        if in_clean_air:
            concentration = 0.0
        elif fresh:
            x, y = self.pose
            concentration = float(self.world.concentration_ppm(x, y, self.p['sensor_height_m'], now - self.started))
        else:
            self.simulated.sample(dt, self.simulated.seen_ppm)  # the sensor goes on; we cannot say where it is
            self.pending_errors.append('no fresh odom: the robot position is unknown')
            return
        self.pending_voltages.append(self.simulated.sample(dt, concentration))

    def publish_plume_view(self):
        x, y = self.plume_cells
        height = self.p['sensor_height_m']
        ppm = self.world.concentration_ppm(x, y, height, time.monotonic() - self.started)
        self.plume_pub.publish(MarkerArray(markers=[plume_marker(
            self.odom_frame, x, y, height, ppm, self.p['plume_view_cell_m'], self.p['plume_view_floor_ppm'])]))

    def setup_serial(self):
        self.hardware = self.p['port']
        self.framer = LineFramer()
        self.sequence = SequenceTracker()
        self.port = None
        self.next_open = 0.0
        self.bad_lines = 0
        self.port_problem = 'not opened yet'

    def read_serial(self, now):
        if self.port is None:
            if now < self.next_open:
                return
            self.next_open = now + self.p['reconnect_s']
            try:
                self.port = serial.serial_for_url(self.p['port'], baudrate=self.p['baudrate'], timeout=0)
                self.framer = LineFramer()
                self.port_problem = ''
                self.get_logger().info(f'serial port {self.p["port"]} open')
            except (serial.SerialException, OSError, ValueError) as error:
                self.port_problem = f'cannot open {self.p["port"]}: {error}'
                self.get_logger().error(self.port_problem, throttle_duration_sec=LOG_THROTTLE_S)
                return
        try:
            data = self.port.read(max(1, self.port.in_waiting))
        except (serial.SerialException, OSError) as error:
            self.port_problem = f'{self.p["port"]} failed: {error}; reopening'
            self.get_logger().error(self.port_problem, throttle_duration_sec=LOG_THROTTLE_S)
            self.close_port()
            return
        for result in self.framer.feed(data):
            if isinstance(result, LineError):
                self.bad_lines += 1
                self.pending_errors.append(f'{result.reason}: {result.line!r}')
            else:
                self.sequence.update(result.seq)
                self.pending_voltages.append(result.voltage_v)

    def close_port(self):
        if self.port is not None:
            try:
                self.port.close()
            except Exception:  # closing a vanished device may fail too; it is gone either way
                pass
            self.port = None

    def on_adc(self, msg: AdcSample):
        if msg.channel == self.p['adc_channel']:
            self.pending_voltages.append(msg.voltage_v)

    # --- publishing ----------------------------------------------------------------------------------------
    def on_tick(self):
        now = time.monotonic()
        dt, self.tick_time = now - self.tick_time, now
        if self.p['mode'] == 'sim':
            self.sample_sim(now, dt)
        elif self.p['source'] == 'serial':
            self.read_serial(now)
        voltages, errors = self.pending_voltages, self.pending_errors
        self.pending_voltages, self.pending_errors = [], []
        if errors:
            self.get_logger().warn(f'{len(errors)} bad input(s), e.g. {errors[0]}', throttle_duration_sec=LOG_THROTTLE_S)
        if not voltages and not errors:
            return  # nothing new: a stale source shows in diagnostics
        powered_s = now - self.started
        if voltages:
            self.last_sample_time = now
            reading = self.readout.process_window(powered_s, voltages)  # a window with a rail sample: a fault
        else:
            reading = dataclasses.replace(self.readout.process(powered_s, math.nan), detail=errors[0])
        if reading.status in (Status.SENSOR_FAULT, Status.BAD_INPUT) and voltages:
            self.get_logger().warn(reading.detail, throttle_duration_sec=LOG_THROTTLE_S)
        if self.last is not None and self.last.status == Status.NOT_CALIBRATED and reading.status == Status.OK:
            self.get_logger().info(f'calibrated: R0 = {self.readout.r0_ohm:.0f} Ohm')
        self.counts[reading.status.name] += 1
        self.last = reading
        msg = GasReading(gas=self.p['gas'], sensor_voltage_v=reading.voltage_v, rs_r0=reading.rs_r0,
                         concentration_ppm=reading.concentration_ppm, warmed_up=reading.warmed_up,
                         status=int(reading.status))
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.header.frame_id = 'base_link'
        self.gas_pub.publish(msg)

    def publish_diagnostics(self):
        now = time.monotonic()
        values = {'mode': self.p['mode'], 'gas': self.p['gas'], 'r0_ohm': self.readout.r0_ohm or 'not calibrated',
                  **{f'readings_{name.lower()}': count for name, count in self.counts.items()}}
        if self.last is not None:
            values.update(status=self.last.status.name, voltage_v=self.last.voltage_v, rs_r0=self.last.rs_r0,
                          concentration_ppm=self.last.concentration_ppm)
        if self.p['mode'] == 'real' and self.p['source'] == 'serial':
            values.update(port=self.p['port'], bad_lines=self.bad_lines, lost_lines=self.sequence.lost)
        stale = self.last_sample_time is None or now - self.last_sample_time > self.p['stale_s']
        if self.p['mode'] == 'real' and self.p['source'] == 'serial' and self.port_problem:
            level, message = diagnostics.ERROR, self.port_problem
        elif stale and now - self.started > self.p['stale_s']:
            level, message = diagnostics.ERROR, 'no samples' + (' (no fresh odom)' if self.p['mode'] == 'sim' else '')
        elif self.last is None:
            level, message = diagnostics.WARN, 'starting'
        elif self.last.status == Status.OK:
            level, message = diagnostics.OK, f'{self.last.concentration_ppm:.1f} ppm {self.p["gas"]}'
        elif self.last.status in (Status.WARMING_UP, Status.NOT_CALIBRATED):
            level, message = diagnostics.WARN, self.last.detail
        else:
            level, message = diagnostics.ERROR, self.last.detail
        self.diagnostics.publish(level, message, values)

    def on_calibrate(self, request, response):
        self.readout.start_calibration()
        response.success = True
        response.message = (f'taking R0 from the next {self.p["calibration_s"]:g} s of warm samples: keep the sensor '
                            'in clean air' + (' (the simulated sensor is moved to clean air meanwhile)' if self.p['mode'] == 'sim' else ''))
        self.get_logger().info(response.message)
        return response

    def on_shutdown(self):
        if self.p['mode'] == 'real' and self.p['source'] == 'serial':
            self.close_port()


def main(args=None) -> int:
    return run_node(GasSensorNode, args)


if __name__ == '__main__':
    sys.exit(main())
