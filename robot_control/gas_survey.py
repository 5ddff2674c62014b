"""gas_survey: the leak survey of Fig. S14 — visit the spots, dwell, read, estimate the leak, report.

Its strategy (robot_control.survey_strategy) picks each spot: `grid`, the spots of the route file
(config/routes/<route>.yaml, default the 3 x 3 grid) in order, or `adaptive`, the candidate spot over the
route's area that is expected to shrink the leak's uncertainty most per second. For each it sends a straight
nav_msgs/Path from where the robot is to the spot as a goal of path_follower's `follow_path` action, waits for
the goal's result, then dwells `dwell_s` collecting `gas` readings with status OK. A spot's value is the
settled reading (robot_control.leak_estimator.settled_reading: the first-order sensor's destination, so a short
dwell still counts); the leak position comes from the strategy's estimator with the plume model of the route's
world (flow, walls: the known surroundings). It writes spots.csv, gas_map.png, gas_readings.png, readings.csv,
route.csv and summary.json into output_dir, logs the summary and prints it as one JSON line, then exits
(exit_when_done) so a script can wait for it.
"""
import dataclasses
import json
import math
import sys
import time
from pathlib import Path as FilePath

import numpy as np
import rclpy
from msg_defs.msg import GasReading
from nav_msgs.msg import Odometry
from rclpy.node import Node
from visualization_msgs.msg import MarkerArray

from footpad_robot.diagnostics import OK, WARN, DiagnosticsPublisher
from footpad_robot.markers import gas_spot_markers, leak_marker
from footpad_robot.node_runner import run_node
from footpad_robot.parameters import ParameterSpec, declare_parameters, refuse_unless_valid
from footpad_robot.paths import resolve_config_file
from robot_control.follow_path_client import FollowPathClient
from robot_control.gas_survey_report import SpotResult, summary, write_all
from robot_control.leak_estimator import settled_reading
from robot_control.path_files import load_route
from robot_control.path_msgs import path_message
from robot_control.source_term import NoiseModel
from robot_control.survey_strategy import STRATEGIES, AdaptiveOptions, SurveyModel, TravelModel, make_strategy
from robot_driver.gas.sensor_model import load_sensor_config
from robot_sim.gas_world import read_sources
from robot_sim.plume import read_world

TICK_S = 0.1
TRACE_EVERY_S = 0.1   # odom samples kept for the map and route.csv
LOG_THROTTLE_S = 10.0
STILL_M = 0.001       # the robot has stopped when it moves less than this ...
STILL_S = 0.3         # ... over this long
STOP_TIMEOUT_S = 3.0  # dwell anyway if it has not stopped by then

PARAMETERS = [
    ParameterSpec('route', 'string', 'spots to visit: config/routes/<name>.yaml or a path', read_only=True),
    ParameterSpec('dwell_s', 'double', 'time spent at each spot [s]', read_only=True, range=(0.0, 3600.0)),
    ParameterSpec('leg_timeout_s', 'double', 'a spot not reached in this time is skipped [s]', read_only=True, range=(1.0, 3600.0)),
    ParameterSpec('waypoint_spacing_m', 'double', 'spacing of the poses on each leg path [m]', read_only=True, range=(0.001, 0.1)),
    ParameterSpec('sensor_config', 'string', 'sensor file for T90 and the law floor: config/gas/<name>.yaml', read_only=True),
    ParameterSpec('fit_diffusivity', 'bool', "fit the plume's turbulent diffusivity too (else the world's)", read_only=True),
    ParameterSpec('source_height_m', 'double', 'height the estimate assumes for the leak (the pipe axis) [m]', read_only=True, range=(0.0, 1.0)),
    ParameterSpec('sensor_height_m', 'double', 'height of the sensor above the floor [m]', read_only=True, range=(0.0, 0.1)),
    ParameterSpec('output_dir', 'string', 'folder for spots.csv, gas_map.png, gas_readings.png, readings.csv, route.csv, '
                  'summary.json', read_only=True),
    ParameterSpec('exit_when_done', 'bool', 'end the process after the report', read_only=True),
    ParameterSpec('strategy', 'string', "grid: the route's spots in order; adaptive: next spot by expected "
                  'uncertainty reduction (source-term estimation)', read_only=True, choices=STRATEGIES),
    ParameterSpec('true_world', 'string', "sim: the world the sensor samples (config/worlds/<name>.yaml), whose "
                  "source the error is measured against; '': none (real runs)", read_only=True),
    ParameterSpec('adaptive_spacing_m', 'double', "adaptive: candidate spots' lattice spacing over the route's area [m]",
                  read_only=True, range=(0.005, 1.0)),
    ParameterSpec('adaptive_stop_std_m', 'double', "adaptive: stop when the leak position's posterior spread is below this [m]",
                  read_only=True, range=(0.0, 1.0)),
    ParameterSpec('adaptive_max_spots', 'int', 'adaptive: at most this many spots', read_only=True, range=(1, 1000)),
    ParameterSpec('adaptive_max_survey_s', 'double', 'adaptive: no spot that would end later than this [s]',
                  read_only=True, range=(1.0, 86400.0)),
    ParameterSpec('adaptive_travel_speed_m_s', 'double', "adaptive: the legs' mean speed, for the time a spot costs [m/s]",
                  read_only=True, range=(0.001, 1.0)),
    ParameterSpec('adaptive_leg_overhead_s', 'double', 'adaptive: start and stop time of a leg [s]', read_only=True,
                  range=(0.0, 60.0)),
    ParameterSpec('adaptive_prior', 'string', 'adaptive: the leak anywhere in the area, or on the pipe (model world)',
                  read_only=True, choices=('area', 'pipe')),
    ParameterSpec('model_error_log10', 'double', "adaptive: the plume model's own error per spot (log10 ppm)",
                  read_only=True, range=(0.001, 3.0)),
    ParameterSpec('intermittency_cv', 'double', "adaptive: readings' std / mean the dwell averages over", read_only=True,
                  range=(0.0, 10.0)),
    ParameterSpec('intermittency_correlation_s', 'double', "adaptive: time between independent looks at the plume [s]",
                  read_only=True, range=(0.01, 600.0)),
]


class GasSurvey(Node):
    def __init__(self):
        super().__init__('gas_survey')
        self.p = declare_parameters(self, PARAMETERS)
        self.add_on_set_parameters_callback(refuse_unless_valid(PARAMETERS))
        route_path = resolve_config_file(self.p['route'], 'routes')
        self.route = load_route(route_path)
        self.spots_xy = np.asarray(self.route['spots'], float).reshape(-1, 2)
        self.frame_id = self.route.get('frame_id', 'odom')
        # The estimators' model: the closed-form plume's surroundings (its sources are not used).
        self.world_doc, self.world = read_world(resolve_config_file(self.route['world'], 'worlds'))
        self.true_sources = []
        if self.p['true_world']:
            self.true_sources = [s.position_m[:2] for s in read_sources(resolve_config_file(self.p['true_world'], 'worlds'))]
        self.sensor = load_sensor_config(resolve_config_file(self.p['sensor_config'], 'gas'))
        self.strategy = None  # made when the survey starts (the sensor's floor depends on the gas)
        self.targets = []  # the spot each leg went to, in order
        self.route_rows = []  # (t, x, y, state, spot, target x, target y) for route.csv

        self.follower = FollowPathClient(self)
        self.create_subscription(Odometry, 'odom', self.on_odom, 10)
        self.create_subscription(GasReading, 'gas', self.on_gas, 50)
        self.pose = None
        self.trace, self.trace_time = [], 0.0
        self.gas_ok = False
        self.gas_name = ''
        self.leg = None  # the follow_path goal of the current leg
        self.dwell_readings = []  # (header stamp, ppm) of the current dwell
        self.dwell_clock = []  # (survey time, ppm) of the current dwell, for readings.png
        self.dwell_series = []  # dwell_clock of each spot
        self.dwell_poses = []
        self.recent_poses = []  # (t, x, y) while waiting for the robot to stop
        self.leg_start = 0.0
        self.results = []
        self.state, self.state_since = 'waiting', time.monotonic()
        self.started = None
        self.create_timer(TICK_S, self.on_tick)
        self.diagnostics = DiagnosticsPublisher(self)
        self.create_timer(1.0, self.publish_diagnostics)
        self.markers = self.create_publisher(MarkerArray, 'markers', 10)  # for RViz, beside robot_markers'
        self.odom_frame = 'odom'  # as the odom messages name it (robot2/odom in a fleet)
        self.leak_markers = []
        self.get_logger().info(
            f'gas_survey started: {self.p["strategy"]} survey over {len(self.spots_xy)} spots of {route_path.name}, '
            f'dwell {self.p["dwell_s"]:g} s, model world {self.route["world"]}; waiting for odom, OK gas readings and '
            'a path follower')

    # --- inputs --------------------------------------------------------------------------------------------
    def on_odom(self, msg):
        position = msg.pose.pose.position
        if not (math.isfinite(position.x) and math.isfinite(position.y)):
            return
        self.pose = (position.x, position.y)
        self.odom_frame = msg.header.frame_id or 'odom'
        now = time.monotonic()
        if self.started is not None and now - self.trace_time >= TRACE_EVERY_S:
            self.trace.append(self.pose)
            self.trace_time = now
            self.log_route(now)
        if self.state == 'dwelling':
            self.dwell_poses.append(self.pose)
        elif self.state == 'stopping':
            self.recent_poses.append((now, *self.pose))

    def on_gas(self, msg):
        self.gas_name = msg.gas
        ok = msg.status == GasReading.STATUS_OK and math.isfinite(msg.concentration_ppm)
        self.gas_ok = self.gas_ok or ok
        if ok and self.state == 'dwelling':
            stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
            self.dwell_readings.append((stamp, msg.concentration_ppm))
            self.dwell_clock.append((time.monotonic() - self.started, msg.concentration_ppm))

    def publish_diagnostics(self):
        skipped = sum(1 for spot in self.results if not spot.reached)
        spot = f'spot {min(len(self.results) + 1, len(self.spots_xy))}/{len(self.spots_xy)}'
        self.diagnostics.publish(WARN if skipped else OK, f'{self.state}: {spot}' + (f', {skipped} skipped' if skipped else ''),
                                 {'state': self.state, 'spots_done': len(self.results), 'spots_skipped': skipped})
        self.publish_markers()

    def publish_markers(self):
        """The spots (where each reading was taken, coloured by it; planned ones grey) and the leak estimate."""
        spots = [(s.reached_x_m, s.reached_y_m, s.settled_ppm, True) if s.reached else (s.target_x_m, s.target_y_m, math.nan, False)
                 for s in self.results]
        if self.p['strategy'] == 'grid':  # the spots still to come are known only on the grid
            spots += [(x, y, math.nan, False) for x, y in self.spots_xy[len(self.results):]]
        self.markers.publish(MarkerArray(markers=gas_spot_markers(self.odom_frame, spots) + self.leak_markers))

    # --- the survey ----------------------------------------------------------------------------------------
    def enter(self, state):
        self.state, self.state_since = state, time.monotonic()
        if self.started is not None and self.pose is not None:
            self.log_route(self.state_since)

    def log_route(self, now):
        target = self.targets[-1] if self.targets else (math.nan, math.nan)
        # the spot it is going to, numbered from 1 as everywhere (0: none yet)
        self.route_rows.append((now - self.started, *self.pose, self.state, len(self.targets), *target))

    def on_tick(self):
        now = time.monotonic()
        if self.state == 'waiting':
            missing = [name for name, ready in (('odom', self.pose is not None), ('OK gas readings', self.gas_ok),
                                                ("path_follower's follow_path action", self.follower.server_ready()))
                       if not ready]
            if missing:
                self.get_logger().info(f'waiting for {", ".join(missing)}', throttle_duration_sec=LOG_THROTTLE_S)
                return
            self.started = now
            self.trace.append(self.pose)
            self.strategy = self.make_strategy()
            self.go_to_next_spot()
        elif now - self.leg_start > self.p['leg_timeout_s'] and self.state in ('moving', 'stopping'):
            self.get_logger().warn(f'spot {len(self.results) + 1} not reached in {self.p["leg_timeout_s"]:g} s: skipped')
            self.follower.cancel(self.leg)
            self.record_spot(reached=False)
            self.go_to_next_spot()
        elif self.state == 'moving' and self.leg.done and not self.leg.completed:
            self.get_logger().warn(f'spot {len(self.results) + 1}: the follow_path goal ended {self.leg.status_name}'
                                   f'{": " + self.leg.result.message if self.leg.result else ""}; skipped')
            self.record_spot(reached=False)
            self.go_to_next_spot()
        elif self.state == 'moving' and self.leg.done:
            self.recent_poses = []
            self.enter('stopping')
        elif self.state == 'stopping' and (self.robot_still(now) or now - self.state_since > STOP_TIMEOUT_S):
            # Readings count from when the robot stands still, wherever that is: the fit uses the position
            # reached, so a robot that stopped short of or past the spot still gives a good reading.
            self.dwell_readings, self.dwell_poses, self.dwell_clock = [], [], []
            self.enter('dwelling')
        elif self.state == 'dwelling' and now - self.state_since >= self.p['dwell_s']:
            self.record_spot(reached=True)
            self.go_to_next_spot()

    def robot_still(self, now) -> bool:
        window = [(x, y) for t, x, y in self.recent_poses if now - t <= STILL_S]
        if not self.recent_poses or now - self.recent_poses[0][0] < STILL_S or len(window) < 2:
            return False
        return float(np.ptp(np.asarray(window), axis=0).max()) < STILL_M

    def make_strategy(self):
        p = self.p
        floor = float(self.sensor.law(self.gas_name).a) if self.gas_name in self.sensor.gases else 0.0
        model = SurveyModel(self.world, p['source_height_m'], p['sensor_height_m'], floor, p['fit_diffusivity'])
        options = AdaptiveOptions(
            candidate_spacing_m=p['adaptive_spacing_m'], stop_std_m=p['adaptive_stop_std_m'],
            max_spots=p['adaptive_max_spots'], max_survey_s=p['adaptive_max_survey_s'],
            travel=TravelModel(p['adaptive_travel_speed_m_s'], p['adaptive_leg_overhead_s']), prior=p['adaptive_prior'],
            noise=NoiseModel(p['model_error_log10'], p['intermittency_cv'], p['intermittency_correlation_s']))
        return make_strategy(p['strategy'], self.spots_xy, model, p['dwell_s'], options, self.world_doc.get('pipe'))

    def go_to_next_spot(self):
        target = self.strategy.next_spot(np.asarray(self.pose, float), time.monotonic() - self.started)
        if target is None:
            self.get_logger().info(f'survey over: {self.strategy.stop_reason}')
            self.finish()
            return
        self.targets.append(tuple(float(v) for v in target))
        self.leg_start = time.monotonic()
        self.send_leg(np.asarray(target, float))

    def send_leg(self, target):
        """A straight path from the robot to target; the robot follows it with pure pursuit."""
        start = np.asarray(self.pose, float)
        length = float(np.hypot(*(target - start)))
        if length < self.p['waypoint_spacing_m']:  # already there (a path needs two distinct points)
            self.recent_poses = []
            self.enter('stopping')
            return
        steps = max(1, int(math.ceil(length / self.p['waypoint_spacing_m'])))
        leg = start + np.linspace(0.0, 1.0, steps + 1)[:, None] * (target - start)
        self.leg = self.follower.send(path_message(leg, self.get_clock().now().to_msg(), self.frame_id))
        self.enter('moving')
        self.get_logger().info(f'spot {len(self.results) + 1} ({self.p["strategy"]}): going to ({target[0]:.3f}, '
                               f'{target[1]:.3f}) m, {length:.3f} m away')

    def record_spot(self, reached: bool):
        index = len(self.results)
        target = self.targets[index]
        if reached and self.dwell_readings:
            times, values = zip(*self.dwell_readings)
            settled = settled_reading(times, values, self.sensor.t90_s)
        else:
            settled = settled_reading([], [], self.sensor.t90_s)
        where = np.mean(self.dwell_poses, axis=0) if reached and self.dwell_poses else (math.nan, math.nan)
        result = SpotResult(index, float(target[0]), float(target[1]), float(where[0]), float(where[1]),
                            settled.settled_ppm, settled.mean_ppm, settled.count, reached and settled.count > 0)
        self.results.append(result)
        self.dwell_series.append(self.dwell_clock if reached else [])
        if result.reached:
            self.strategy.record((result.reached_x_m, result.reached_y_m), result.settled_ppm, self.p['dwell_s'])
        if result.reached:
            self.get_logger().info(
                f'spot {index + 1}: at ({result.reached_x_m:.3f}, {result.reached_y_m:.3f}) m, settled '
                f'{result.settled_ppm:.1f} ppm (mean {result.mean_ppm:.1f}, {result.readings} readings)')

    def finish(self):
        self.enter('done')
        usable = [s for s in self.results if s.reached and math.isfinite(s.settled_ppm)]
        estimate, fitted = None, None
        try:
            estimate = self.strategy.estimate([(s.reached_x_m, s.reached_y_m) for s in usable],
                                              [s.settled_ppm for s in usable])
            position = (*estimate.position_m, self.p['source_height_m'])
            world = dataclasses.replace(self.world, flow=dataclasses.replace(
                self.world.flow, diffusivity_m2_per_s=estimate.diffusivity_m2_per_s))
            fitted = lambda x, y: world.source_ppm(position, estimate.emission_m3_per_s, x, y, self.p['sensor_height_m'])
        except ValueError as error:
            self.get_logger().error(f'no leak estimate: {error}')
        true_xy = self.true_source_xy(estimate)
        if estimate is not None:
            self.leak_markers = leak_marker(self.odom_frame, estimate.position_m, estimate.position_std_m)
        self.publish_markers()
        output_dir = FilePath(self.p['output_dir']).expanduser().resolve()
        result = summary(estimate, self.results, true_xy, float(self.route.get('spacing_m', math.nan)),
                         time.monotonic() - self.started, output_dir)
        result.update(strategy=self.p['strategy'], stop_reason=self.strategy.stop_reason)
        if hasattr(self.strategy, 'estimator'):
            result['posterior_std_m'] = round(self.strategy.estimator.summary().std_m, 4)
        write_all(output_dir, self.results, self.trace, estimate, fitted, true_xy, self.world_doc.get('pipe'),
                  self.gas_name, result, self.dwell_series, self.route_rows)
        line = json.dumps(result)
        self.get_logger().info(f'survey done: {line}')
        print(line, flush=True)
        if self.p['exit_when_done']:
            rclpy.try_shutdown()

    def true_source_xy(self, estimate):
        """The true world's source nearest the estimate (the world file knows it in simulation)."""
        if not self.true_sources:
            return None
        candidates = self.true_sources
        if estimate is None:
            return candidates[0]
        return min(candidates, key=lambda xy: math.hypot(xy[0] - estimate.position_m[0], xy[1] - estimate.position_m[1]))


def main(args=None) -> int:
    return run_node(GasSurvey, args)


if __name__ == '__main__':
    sys.exit(main())
