#!/usr/bin/env bash
# The main job: the simulated robot, headless, no hardware. Starts the sim stack with a recorder, drives the
# figure-8 of two 50 mm circles with the path follower, runs the gas-leak survey of Fig. S14 with a short
# dwell, stops everything (driver first), then writes the plots and prints the summary. Everything lands in
# one folder: demo_bag/ (every topic, a rosbag2 bag: ros2 bag play, Foxglove), path.png, drive.png, gas_map.png,
# gas_readings.png, spots.csv, readings.csv, route.csv, summary.json and the nodes' logs.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

usage() {
    cat <<USAGE
usage: scripts/demo.sh [--out DIR] [--dwell SECONDS] [--substrate paper|polymer|metal] [--stamped] [--viz]
  --out DIR       output folder (default: out/demo in the checkout)
  --dwell S       survey dwell at each of the 9 spots [s] (default: 5; the paper used 60)
  --substrate S   substrate preset (default: paper)
  --stamped       cmd_vel as geometry_msgs/TwistStamped on every node (config/stack/stamped_cmd_vel.yaml)
  --viz           also start foxglove_bridge, to watch the run live in Foxglove (ws://127.0.0.1:8765)
USAGE
}
out="$root/out/demo" dwell=5 substrate=paper stamped="" viz=0
while (( $# )); do
    case $1 in
        --out) out=$2; shift 2 ;;
        --dwell) dwell=$2; shift 2 ;;
        --substrate) substrate=$2; shift 2 ;;
        --viz) viz=1; shift ;;
        --stamped) stamped=1; shift ;;
        -h|--help) usage; exit 0 ;;
        *) echo "demo.sh: unknown argument $1" >&2; usage >&2; exit 2 ;;
    esac
done

"$root/scripts/ensure_venv.sh" || exit 1
source "$root/scripts/ros_env.sh"
source "$root/scripts/lib/stack.sh"
rm -rf "$out" && mkdir -p "$out"
out=$(cd "$out" && pwd)
stack_init "$out/logs"
started=$SECONDS

params() {
    printf '%s\n' --ros-args --params-file "$root/config/$1.yaml"
    # The survey's robot: the gas-sensing robot of Fig. S14 (Table S2 #8), in the simulator and the controller.
    printf '%s\n' --params-file "$root/config/stack/gas_sensing_robot.yaml"
    [[ -z $stamped ]] || printf '%s\n' --params-file "$root/config/stack/stamped_cmd_vel.yaml"
}
mapfile -t args < <(params recorder)
stack_start recorder recorder "${args[@]}" -p "output:=$out/demo_bag"
if (( viz )); then
    mapfile -t args < <(params foxglove_bridge)
    stack_start foxglove_bridge foxglove_bridge "${args[@]}"
    mapfile -t args < <(params robot_markers)
    stack_start robot_markers robot_markers "${args[@]}"
    stack_live_view_hint "$root"
fi
mapfile -t args < <(params sim_node)
stack_start sim_node sim_node "${args[@]}" -p "substrate:=$substrate"
mapfile -t args < <(params driver_node)
stack_start_driver driver_node driver_node "${args[@]}" -p mode:=sim
mapfile -t args < <(params controller_node)
stack_start controller_node controller_node "${args[@]}" -p "substrate:=$substrate"
mapfile -t args < <(params gas_sensor_node)
(( viz )) && args+=(-p plume_view_rate:=1.0)  # the live view's plume
# The simulated heater needs no 3-minute warm-up: 5 s, then R0 from 5 s of clean air during the figure-8.
stack_start gas_sensor_node gas_sensor_node "${args[@]}" -p mode:=sim -p warmup_s:=5.0 -p calibration_s:=5.0
mapfile -t args < <(params path_follower)
stack_start path_follower path_follower "${args[@]}"

stack_log "1/3 following the figure-8 (two 50 mm circles)"
stack_start figure8 follow_path figure8_50mm --timeout 90
stack_wait_for figure8 || { stack_log "the figure-8 did not complete: see $out/logs"; exit 1; }

stack_log "2/3 gas survey: 9 spots, ${dwell} s each"
mapfile -t args < <(params gas_survey)
stack_start gas_survey gas_survey "${args[@]}" -p "dwell_s:=$dwell" -p "output_dir:=$out"
stack_wait_for gas_survey || { stack_log "the survey did not complete: see $out/logs"; exit 1; }

stack_log "3/3 stopping the stack and writing the report"
stack_stop
(( STACK_FAILED == 0 )) || { stack_log "a node failed while stopping: see $out/logs"; exit 1; }
run_report "$out/demo_bag" --out "$out" > "$out/logs/run_report.json" || exit 1
python - "$out" "$((SECONDS - started))" <<'PY'
import json, sys
from pathlib import Path
out, seconds = Path(sys.argv[1]), int(sys.argv[2])
run = json.loads((out / 'run_summary.json').read_text())
survey = json.loads((out / 'summary.json').read_text()) if (out / 'summary.json').is_file() else {}
figure8 = run['paths'][0] if run['paths'] else {}
summary = {
    'distance_m': run['distance_m'],
    'mean_speed_m_s': run['mean_speed_m_s'],
    'figure8_rms_cross_track_m': figure8.get('rms_cross_track_m'),
    'leak_estimate_m': survey.get('leak_estimate_m'),
    'true_source_m': survey.get('true_source_m'),
    'leak_error_m': survey.get('error_m'),
    'wall_time_s': seconds,
    'output': str(out),
}
(out / 'demo_summary.json').write_text(json.dumps(summary, indent=2) + '\n')
print(json.dumps(summary))
PY
