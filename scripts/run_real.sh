#!/usr/bin/env bash
# Start the stack for the physical robot without a launch system: driver_node in real mode on the given
# device and port, controller_node, gas_sensor_node (fed by the board's ADC stream, or its own serial port),
# and path_follower with --path. Ctrl-C, SIGTERM or the death of any node stops every node, the driver first,
# so high voltage goes off before anything else stops. Works the same against board_emulator/scpi_emulator.
# The robot's odom comes from a pose source: --pose camera (pose_tracker on an overhead camera) or --pose mocap
# (mocap_tracker on a motion-capture system); without one, nothing publishes odom.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

usage() {
    cat <<USAGE
usage: scripts/run_real.sh --device board|generator --port URL [--substrate S] [--params FILE] [--path FILE]
                           [--gas-port URL] [--namespace NS] [--viz] [--logs DIR]
                           [--pose camera --camera URL|DEVICE --camera-config FILE [--marker-id N]]
                           [--pose mocap --mocap TYPE --mocap-host HOST --body NAME [--up-axis z_up|y_up]]
  --device D      board: the untethered board over serial; generator: waveform generator + HV amplifier (SCPI)
  --port URL      the device: board: pyserial URL (/dev/ttyUSB0, ...); generator: VISA resource string
                  (TCPIP0::192.0.2.10::5555::SOCKET, USB0::0x1AB1::0x0642::<serial>::INSTR, ...) (required)
  --substrate S   substrate of the controller's calibration table (default: paper)
  --params FILE   an extra ROS parameter file passed to every node (limits, gains, calibration)
  --path FILE     also start path_follower on this path file
  --gas-port URL  read the gas sensor from its own serial line (default with --device board: the board's ADC)
  --namespace NS  run the robot's nodes under this namespace (one per robot in a fleet)
  --viz           also start foxglove_bridge and robot_markers: the live view in Foxglove (ws://127.0.0.1:8765, see README)
  --logs DIR      where each node's log goes (default: a new folder under /tmp)
  --pose camera   odom from an overhead camera (pose_tracker): --camera is a /dev/videoN, its index, an
                  http(s):// MJPEG or rtsp:// URL or a video file; --camera-config the calibration that
                  calibrate_camera wrote; --marker-id the robot's fiducial (default 0). docs/pose_tracking.md
  --pose mocap    odom from motion capture (mocap_tracker, libmotioncapture): --mocap optitrack|vicon|qualisys|
                  vrpn|..., --mocap-host its address, --body the rigid body's name, --up-axis (default z_up)
Without --pose nothing publishes odom: path following, the controller's feedback and the gas survey need it.
USAGE
}

device="" port="" substrate=paper params="" path="" gas_port="" namespace="" logs="" viz=0
pose="" camera="" camera_config="" marker_id=0 mocap="" mocap_host="" body="" up_axis=z_up
while (( $# )); do
    case $1 in
        --device) device=$2; shift 2 ;;
        --port) port=$2; shift 2 ;;
        --substrate) substrate=$2; shift 2 ;;
        --params) params=$2; shift 2 ;;
        --path) path=$2; shift 2 ;;
        --gas-port) gas_port=$2; shift 2 ;;
        --namespace) namespace=$2; shift 2 ;;
        --logs) logs=$2; shift 2 ;;
        --viz) viz=1; shift ;;
        --pose) pose=$2; shift 2 ;;
        --camera) camera=$2; shift 2 ;;
        --camera-config) camera_config=$2; shift 2 ;;
        --marker-id) marker_id=$2; shift 2 ;;
        --mocap) mocap=$2; shift 2 ;;
        --mocap-host) mocap_host=$2; shift 2 ;;
        --body) body=$2; shift 2 ;;
        --up-axis) up_axis=$2; shift 2 ;;
        -h|--help) usage; exit 0 ;;
        *) echo "run_real.sh: unknown argument $1" >&2; usage >&2; exit 2 ;;
    esac
done
[[ $device == board || $device == generator ]] || { echo "run_real.sh: --device board|generator is required" >&2; usage >&2; exit 2; }
# No default port on purpose: high voltage only ever goes to a device somebody named.
[[ -n $port ]] || { echo "run_real.sh: --port is required (e.g. /dev/ttyUSB0 or TCPIP0::host::5555::SOCKET); refusing to guess" >&2; exit 2; }
[[ -z $params || -f $params ]] || { echo "run_real.sh: no parameter file $params" >&2; exit 2; }
case $pose in
    '') ;;
    camera) [[ -n $camera && -n $camera_config ]] || { echo "run_real.sh: --pose camera needs --camera URL|DEVICE and --camera-config FILE" >&2; exit 2; }
            [[ $marker_id =~ ^[0-9]+$ ]] || { echo "run_real.sh: --marker-id needs a whole number, got '$marker_id'" >&2; exit 2; } ;;
    mocap) [[ -n $mocap && -n $mocap_host && -n $body ]] || { echo "run_real.sh: --pose mocap needs --mocap TYPE, --mocap-host HOST and --body NAME" >&2; exit 2; } ;;
    *) echo "run_real.sh: --pose must be camera or mocap, got '$pose'" >&2; exit 2 ;;
esac

"$root/scripts/ensure_venv.sh" || exit 1
source "$root/scripts/ros_env.sh"
source "$root/scripts/lib/stack.sh"
stack_init "${logs:-$(mktemp -d /tmp/footpad_real.XXXXXX)}"

ros_args() {  # ros_args NODE -> the --ros-args of one node
    printf '%s\n' --ros-args --params-file "$root/config/$1.yaml"
    [[ -n $params ]] && printf '%s\n' --params-file "$params"
    [[ -n $namespace ]] && printf '%s\n' -r "__ns:=/$namespace"
    return 0
}

# The pose source first: the follower and the controller's feedback wait for its odom.
case $pose in
    camera) mapfile -t args < <(ros_args pose_tracker)
            stack_realtime pose_tracker pose_tracker "${args[@]}" -p "source:=$camera" -p "camera_config:=$camera_config" \
                -p "marker_ids:=[$marker_id]" ;;
    mocap) mapfile -t args < <(ros_args mocap_tracker)
           stack_realtime mocap_tracker mocap_tracker "${args[@]}" -p "mocap_type:=$mocap" -p "mocap_host:=$mocap_host" \
               -p "body:=$body" -p "up_axis:=$up_axis" ;;
    '') stack_log "no pose source (--pose camera|mocap): nothing publishes odom, so path following, the controller's feedback (open loop instead) and the gas survey cannot work; teleop does"
        [[ -n $path ]] && stack_log "--path $path: path_follower starts but waits for odom until a pose source runs" ;;
esac
mapfile -t args < <(ros_args driver_node)
stack_start_driver driver_node driver_node "${args[@]}" -p mode:=real -p "device:=$device" -p "port:=$port"
mapfile -t args < <(ros_args controller_node)
stack_start controller_node controller_node "${args[@]}" -p "substrate:=$substrate"
mapfile -t args < <(ros_args gas_sensor_node)
if [[ -n $gas_port ]]; then
    stack_start gas_sensor_node gas_sensor_node "${args[@]}" -p mode:=real -p source:=serial -p "port:=$gas_port"
elif [[ $device == board ]]; then
    stack_start gas_sensor_node gas_sensor_node "${args[@]}" -p mode:=real -p source:=board
fi
if [[ -n $path ]]; then
    mapfile -t args < <(ros_args path_follower)
    stack_start path_follower path_follower "${args[@]}" -p "path_file:=$path" \
        -p "latency_compensation:=$([[ -n $pose ]] && echo true || echo false)"
fi
if (( viz )); then
    mapfile -t args < <(ros_args foxglove_bridge)
    stack_start foxglove_bridge foxglove_bridge "${args[@]}"
    mapfile -t args < <(ros_args robot_markers)  # the live view's robot: body and pads coloured by bias
    stack_start robot_markers robot_markers "${args[@]}"
fi

cat >&2 <<HOWTO

The robot stack is running on $device at $port, pose from ${pose:-nothing (no odom)} (logs in $STACK_LOG_DIR). Drive it with
    source scripts/ros_env.sh && teleop_key${namespace:+ --ros-args -r __ns:=/$namespace}
Ctrl-C stops every node, the driver first (high voltage off). E-stop, every robot on this ROS domain:
    ros2 service call /${namespace:+$namespace/}estop std_srvs/srv/Trigger   (or data: true on /estop; reset: estop_reset)
HOWTO
(( viz )) && stack_live_view_hint "$root"
stack_wait
