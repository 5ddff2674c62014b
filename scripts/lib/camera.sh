# Sourced by run_sim.sh --camera: the camera in the loop, after sim_node (whose odom is ground_truth/odom).
#
#   camera_start CAMERA_CONFIG ROS_ARGS_FUNCTION
# starts camera_emulator (HTTP MJPEG on a free port of 127.0.0.1) and pose_tracker reading that stream with
# the same camera calibration, so the other nodes see only the tracked odom. Needs stack.sh's stack_start.

camera_start() {
    local config=$1 ros_args_function=$2 url="" waited=0 args
    mapfile -t args < <("$ros_args_function" camera_emulator)
    stack_realtime camera_emulator camera_emulator "${args[@]}" -p "camera_config:=$config" -p port:=0
    # The emulator prints its URL when it is ready; the tracker reads the stream like an IP camera's.
    while [[ -z $url ]] && (( waited < 600 )); do
        url=$(grep -o 'started: http://[^ ]*' "$STACK_LOG_DIR/camera_emulator.log" 2>/dev/null | head -n 1 | cut -d' ' -f2)
        [[ -n $url ]] || { stack_alive || return 1; sleep 0.1; waited=$((waited + 1)); }
    done
    [[ -n $url ]] || { stack_log "camera_emulator did not start within 60 s"; return 1; }
    mapfile -t args < <("$ros_args_function" pose_tracker)
    stack_realtime pose_tracker pose_tracker "${args[@]}" -p "camera_config:=$config" -p "source:=$url"
}
