#!/usr/bin/env bash
# Start the simulated robot stack without a launch system: sim_node, driver_node (mode sim), controller_node,
# gas_sensor_node, and path_follower with --path. Ctrl-C, SIGTERM or the death of any node stops every node,
# drivers first. With --robots N, one sim_node simulates robot1..robotN and each robot gets its own driver,
# controller and gas sensor under its namespace. With --camera, the robot is seen through camera_emulator and
# pose_tracker: sim_node's odom becomes ground_truth/odom and every other node sees only the tracked odom.
# Above FLEET_ABOVE robots (or with --layout fleet) fleet_host processes host the robots' nodes, up to
# FLEET_HOST_ROBOTS robots each.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

usage() {
    cat <<USAGE
usage: scripts/run_sim.sh [--robots N] [--substrate paper|polymer|metal] [--params FILE] [--path FILE]
                          [--sim-time] [--markers] [--viz] [--logs DIR] [--camera [--camera-config NAME]] [--stamped]
  --robots N      simulate N robots in one sim_node, namespaces robot1..robotN (default: 1, no namespace)
  --substrate S   substrate preset for the simulator and the controller's calibration (default: paper)
  --params FILE   an extra ROS parameter file passed to every node (after the defaults, so it wins)
  --path FILE     also start path_follower on this path file (config/paths/*.yaml or a path)
  --sim-time      sim_node publishes /clock and every node runs with use_sim_time:=true (the simulator's time;
                  its real_time_factor in a --params file then speeds up or slows down the whole stack)
  --markers       also start robot_markers per robot: the body and pads coloured by bias, and the path, for RViz
  --viz           also start foxglove_bridge: the live view in Foxglove (ws://127.0.0.1:8765, see README; implies --markers)
  --logs DIR      where each node's log goes (default: a new folder under /tmp)
  --camera        camera in the loop: camera_emulator renders sim_node's pose (ground_truth/odom) as an HTTP
                  MJPEG stream on 127.0.0.1, pose_tracker tracks it and publishes odom (one robot)
  --camera-config NAME  the virtual camera (config/camera/<name>.yaml; default emulated_overhead: 0.2 mm/px,
                  the figure-8; emulated_overhead_wide: 0.42 mm/px over 242 x 430 mm, the figure-8, square and survey)
  --stamped       cmd_vel as geometry_msgs/TwistStamped on every node (config/stack/stamped_cmd_vel.yaml)
  --layout L      processes: one process per node; fleet: the robots' nodes (the same topics, parameters,
                  services) in fleet_host processes of up to $FLEET_HOST_ROBOTS robots (default: fleet above
                  $FLEET_ABOVE robots, else processes)
DDS stays on this machine unless FOOTPAD_DDS=lab or network is set (see README, "DDS").
USAGE
}

FLEET_ABOVE=3  # more robots than this: the fleet layout (README, bench/fleet_cost.py)
# Robots per fleet_host process: a process's start and stop cost grows with the square of its DDS entities
# (every entity created or destroyed republishes the participant's whole entity list), so 20 robots run in 4.
FLEET_HOST_ROBOTS=5
layout=""
robots=1 substrate=paper params="" path="" logs="" sim_time=0 markers=0 viz=0 camera=0 camera_config=emulated_overhead stamped=""
while (( $# )); do
    case $1 in
        --robots) robots=$2; shift 2 ;;
        --substrate) substrate=$2; shift 2 ;;
        --params) params=$2; shift 2 ;;
        --path) path=$2; shift 2 ;;
        --sim-time) sim_time=1; shift ;;
        --markers) markers=1; shift ;;
        --logs) logs=$2; shift 2 ;;
        --viz) viz=1; shift ;;
        --camera) camera=1; shift ;;
        --camera-config) camera_config=$2; shift 2 ;;
        --stamped) stamped=1; shift ;;
        --layout) layout=$2; shift 2 ;;
        -h|--help) usage; exit 0 ;;
        *) echo "run_sim.sh: unknown argument $1" >&2; usage >&2; exit 2 ;;
    esac
done
[[ $robots =~ ^[1-9][0-9]*$ ]] || { echo "run_sim.sh: --robots needs a positive whole number, got '$robots'" >&2; exit 2; }
[[ -z $layout || $layout == processes || $layout == fleet ]] || { echo "run_sim.sh: --layout is processes or fleet, got '$layout'" >&2; exit 2; }
[[ -n $layout ]] || { (( robots > FLEET_ABOVE )) && layout=fleet || layout=processes; }
[[ -z $params || -f $params ]] || { echo "run_sim.sh: no parameter file $params" >&2; exit 2; }
(( viz )) && markers=1  # the live view's 3D scene draws the robot from robot_markers
(( camera == 0 || robots == 1 )) || { echo "run_sim.sh: --camera runs one robot (pose_tracker tracks fleets, but this script does not set one up)" >&2; exit 2; }

"$root/scripts/ensure_venv.sh" || exit 1
source "$root/scripts/ros_env.sh"
source "$root/scripts/lib/stack.sh"
stack_init "${logs:-$(mktemp -d /tmp/footpad_sim.XXXXXX)}"

ros_args() {  # ros_args NODE [NAMESPACE] -> the --ros-args of one node
    local node=$1 namespace=${2:-}
    printf '%s\n' --ros-args --params-file "$root/config/$node.yaml"
    stack_args
    [[ -n $namespace ]] && printf '%s\n' -r "__ns:=/$namespace"
    return 0
}

stack_args() {  # what every node gets after its own parameter file
    [[ -n $stamped ]] && printf '%s\n' --params-file "$root/config/stack/stamped_cmd_vel.yaml"
    [[ -n $params ]] && printf '%s\n' --params-file "$params"
    (( sim_time )) && printf '%s\n' -p use_sim_time:=true
    return 0
}

namespaces=()
if (( robots > 1 )); then
    for (( k = 1; k <= robots; k++ )); do namespaces+=("robot$k"); done
fi
robot_list=$(IFS=,; echo "${namespaces[*]:-}")

sim_remap=()
# The simulator is the ground truth here: its TF goes under ground_truth/, beside the tracker's own frames.
# The camera sees it on the wall clock, so it runs real-time as the camera and the tracker do (config/*.yaml).
(( camera )) && sim_remap=(-r odom:=ground_truth/odom -p frame_prefix:=ground_truth/ -p realtime_priority:=40)
mapfile -t args < <(ros_args sim_node)
(( sim_time )) && args+=(-p publish_clock:=true)
stack_start sim_node sim_node "${args[@]}" -p "substrate:=$substrate" ${robot_list:+-p "robots:=[$robot_list]"} \
    "${sim_remap[@]}"
if (( camera )); then
    source "$root/scripts/lib/camera.sh"
    camera_start "$camera_config" ros_args || { stack_stop; exit 1; }
fi
if [[ $layout == fleet ]]; then
    hosted=(driver_node controller_node gas_sensor_node)
    (( markers )) && hosted+=(robot_markers)
    [[ -n $path ]] && hosted+=(path_follower)
    mapfile -t args < <(printf '%s\n' --ros-args; printf -- "--params-file\n$root/config/%s.yaml\n" "${hosted[@]}"; stack_args)
    host_extra=(-p mode:=sim -p "substrate:=$substrate")
    (( viz )) && host_extra+=(-p plume_view_rate:=1.0)  # the live view's plume
    [[ -n $path ]] && host_extra+=(-p "path_file:=$path" -p "latency_compensation:=$( (( camera )) && echo true || echo false)")
    hosts=$(( (${#namespaces[@]} + FLEET_HOST_ROBOTS - 1) / FLEET_HOST_ROBOTS ))
    (( hosts > 0 )) || hosts=1
    stack_log "fleet layout: every robot's ${hosted[*]} in $hosts fleet_host process(es) of up to $FLEET_HOST_ROBOTS robots (--layout processes: one process per node)"
    for (( host = 0; host < hosts; host++ )); do
        members=$(IFS=,; echo "${namespaces[*]:host * FLEET_HOST_ROBOTS:FLEET_HOST_ROBOTS}")
        stack_start_driver "fleet_host$((host + 1))" fleet_host --robots "$members" \
            --nodes "$(IFS=,; echo "${hosted[*]}")" "${args[@]}" "${host_extra[@]}"
    done
fi
for namespace in "${namespaces[@]:-}"; do
    [[ $layout == fleet ]] && break  # started above
    prefix=${namespace:+$namespace.}
    mapfile -t args < <(ros_args driver_node "$namespace")
    stack_start_driver "${prefix}driver_node" driver_node "${args[@]}" -p mode:=sim
    mapfile -t args < <(ros_args controller_node "$namespace")
    stack_start "${prefix}controller_node" controller_node "${args[@]}" -p "substrate:=$substrate"
    mapfile -t args < <(ros_args gas_sensor_node "$namespace")
    (( viz )) && args+=(-p plume_view_rate:=1.0)  # the live view's plume
    stack_start "${prefix}gas_sensor_node" gas_sensor_node "${args[@]}" -p mode:=sim
    if (( markers )); then
        mapfile -t args < <(ros_args robot_markers "$namespace")
        stack_start "${prefix}robot_markers" robot_markers "${args[@]}"
    fi
    if [[ -n $path ]]; then
        mapfile -t args < <(ros_args path_follower "$namespace")
        stack_start "${prefix}path_follower" path_follower "${args[@]}" -p "path_file:=$path" \
            -p "latency_compensation:=$( (( camera )) && echo true || echo false)"
    fi
done
if (( viz )); then
    mapfile -t args < <(ros_args foxglove_bridge)
    stack_start foxglove_bridge foxglove_bridge "${args[@]}"
fi

ns_example=${namespaces[0]:+/${namespaces[0]}}
stamped_example=${stamped:+-p stamped:=true }
cat >&2 <<HOWTO

The simulated robot is running (logs in $STACK_LOG_DIR). Drive it with
    source scripts/ros_env.sh && teleop_key --ros-args ${stamped_example}-r __ns:=${ns_example:-/}
or follow a path (config/paths/):
    source scripts/ros_env.sh && path_follower --ros-args ${stamped_example}${ns_example:+-r __ns:=$ns_example }-p path_file:=figure8_50mm
Ctrl-C stops every node, the driver first.
HOWTO
(( viz )) && stack_live_view_hint "$root"
(( sim_time )) && echo "Simulated time (--sim-time): give the nodes you start -p use_sim_time:=true too." >&2
stack_wait
