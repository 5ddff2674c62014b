#!/usr/bin/env bash
# The leak survey of Fig. S14 in simulation: starts sim_node, driver_node (mode sim), controller_node,
# path_follower and gas_sensor_node (mode sim, the filament plume world), runs gas_survey (the 3 x 3 grid, or
# the adaptive survey with --strategy adaptive), stops everything cleanly (driver first) when the survey is
# done, and prints the survey's JSON summary as the last line of stdout: leak_estimate_m, true_source_m,
# error_m, spots, ...
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

usage() {
    cat <<USAGE
usage: scripts/gas_survey_sim.sh [--dwell S] [--strategy grid|adaptive] [--world NAME] [--out DIR] [--warmup S]
                                [--timeout S] [--logs DIR] [--stamped]
  --dwell S     dwell at each spot [s] (default: 60, as in the paper)
  --strategy S  grid: the 9 spots of the route in order (default); adaptive: each next spot chosen by
                expected uncertainty reduction, stopping when the leak is known well enough
  --world NAME  the world the sensor samples, config/worlds/NAME.yaml (default: gas_leak_filaments)
  --out DIR     where spots.csv, gas_map.png, gas_readings.png and summary.json go (default: ./gas_survey)
  --warmup S    the simulated sensor's heater warm-up [s] (default: 5; a real MiCS-5524 wants 180)
  --timeout S   give up (and fail) if the survey has not finished after this long [s] (default: 900)
  --logs DIR    each node's log (default: a new folder under /tmp)
  --stamped     cmd_vel as geometry_msgs/TwistStamped on every node (config/stack/stamped_cmd_vel.yaml)
USAGE
}

dwell=60 out=gas_survey warmup=5 timeout=900 logs="" stamped="" strategy=grid world=gas_leak_filaments
while (( $# )); do
    case $1 in
        --dwell) dwell=$2; shift 2 ;;
        --strategy) strategy=$2; shift 2 ;;
        --world) world=$2; shift 2 ;;
        --out) out=$2; shift 2 ;;
        --warmup) warmup=$2; shift 2 ;;
        --timeout) timeout=$2; shift 2 ;;
        --logs) logs=$2; shift 2 ;;
        --stamped) stamped=1; shift ;;
        -h|--help) usage; exit 0 ;;
        *) echo "gas_survey_sim.sh: unknown argument $1" >&2; usage >&2; exit 2 ;;
    esac
done
number='^[0-9]+([.][0-9]+)?$'
for value in "$dwell" "$warmup" "$timeout"; do
    [[ $value =~ $number ]] || { echo "gas_survey_sim.sh: '$value' is not a number of seconds" >&2; exit 2; }
done
[[ $strategy == grid || $strategy == adaptive ]] || { echo "gas_survey_sim.sh: --strategy is grid or adaptive" >&2; exit 2; }
[[ $world =~ ^[A-Za-z0-9_.-]+$ ]] || { echo "gas_survey_sim.sh: --world takes a name of config/worlds/" >&2; exit 2; }
# ROS takes "5" for an integer; these parameters are doubles.
dwell=$(printf '%.3f' "$dwell") warmup=$(printf '%.3f' "$warmup")
mkdir -p "$out" && out=$(cd "$out" && pwd) || { echo "gas_survey_sim.sh: cannot create $out" >&2; exit 2; }
rm -f "$out/summary.json"

"$root/scripts/ensure_venv.sh" || exit 1
source "$root/scripts/ros_env.sh"
source "$root/scripts/lib/stack.sh"
stack_init "${logs:-$(mktemp -d /tmp/footpad_gas_survey.XXXXXX)}"

params() {
    printf '%s\n' --ros-args --params-file "$root/config/$1.yaml"
    # The survey's robot: the gas-sensing robot of Fig. S14 (Table S2 #8), in the simulator and the controller.
    printf '%s\n' --params-file "$root/config/stack/gas_sensing_robot.yaml"
    [[ -z $stamped ]] || printf '%s\n' --params-file "$root/config/stack/stamped_cmd_vel.yaml"
}

mapfile -t args < <(params sim_node);        stack_start sim_node sim_node "${args[@]}"
mapfile -t args < <(params driver_node);     stack_start_driver driver_node driver_node "${args[@]}" -p mode:=sim
mapfile -t args < <(params controller_node); stack_start controller_node controller_node "${args[@]}"
mapfile -t args < <(params path_follower);   stack_start path_follower path_follower "${args[@]}"
mapfile -t args < <(params gas_sensor_node)
stack_start gas_sensor_node gas_sensor_node "${args[@]}" -p mode:=sim -p "warmup_s:=$warmup" -p "world:=$world"
mapfile -t args < <(params gas_survey)
stack_start gas_survey gas_survey "${args[@]}" -p "dwell_s:=$dwell" -p "output_dir:=$out" \
    -p "strategy:=$strategy" -p "true_world:=$world"
# A deadline in the stack: when it runs out, the stack takes it for a dead node and stops everything (a
# failure); stopped early because the survey is done, it exits 0.
stack_start deadline bash -c 'sleep "$1" & trap "kill $! 2>/dev/null; exit 0" INT TERM; wait $!' deadline "$timeout"

started=$SECONDS
stack_wait_for gas_survey
status=$?
stack_log "survey and shutdown took $((SECONDS - started)) s; logs in $STACK_LOG_DIR"
if (( status != 0 )) || [[ ! -f $out/summary.json ]]; then
    stack_log "the survey did not finish (see $STACK_LOG_DIR/gas_survey.log)"
    exit 1
fi
# The summary is the last line either way; without a leak estimate the run failed.
python -c 'import json, sys
summary = json.load(open(sys.argv[1]))
print(json.dumps(summary))
sys.exit(0 if summary["leak_estimate_m"] else 1)' "$out/summary.json"
