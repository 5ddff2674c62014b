# Sourced by the launch-free scripts: start nodes in the background, each with its own log, and stop them all
# cleanly, drivers first so high voltage goes off before anything else stops (processes named fleet_host*
# host drivers: they are stopped with them). Every driver is told at once, then every other node at once.
#
#   stack_init LOG_DIR            once, before anything else (starts lab_discovery_server if FOOTPAD_LAB_SERVE=1)
#   stack_start NAME COMMAND...   start one process, logged to LOG_DIR/NAME.log
#   stack_realtime NAME COMMAND...  the same for a node that runs real-time: -p realtime_priority:=$STACK_REALTIME_PRIORITY
#                                 (40) appended to COMMAND (which holds --ros-args), and on localhost DDS the
#                                 profile without shared memory (config/dds/fastdds_localhost_realtime.xml)
#   stack_start_driver NAME COMMAND...  the same for a driver_node (its COMMAND holds --ros-args), which is
#                                 then configured and activated at once (its autostart, as nav2's lifecycle
#                                 manager does): a driver_node started otherwise waits unconfigured, HV off
#   stack_wait                    until Ctrl-C, SIGTERM or the death of any process started; then stop them
#   stack_stop                    stop everything started (also what the traps and stack_wait call)
# The script's exit code is 0 if everything stopped cleanly when asked, non-zero if a process failed.

# Each job in its own process group: a Ctrl-C at the terminal reaches only the script, which then stops the
# nodes in order instead of all of them at once.
set -m

stack_init() {
    STACK_LOG_DIR=$1
    mkdir -p "$STACK_LOG_DIR"
    STACK_NAMES=()
    STACK_PIDS=()
    STACK_FAILED=0
    STACK_STOPPING=0
    trap 'stack_signal INT' INT
    trap 'stack_signal TERM' TERM
    trap 'stack_stop' EXIT
    # FOOTPAD_DDS=lab with FOOTPAD_LAB_SERVE=1: this host also runs the lab's discovery server
    # (docs/lab_network.md); the nodes start once it listens (or has died: stack_wait reports that), and it
    # stops after them.
    if [[ ${FOOTPAD_DDS:-} == lab && ${FOOTPAD_LAB_SERVE:-0} == 1 ]]; then
        stack_start lab_discovery_server lab_discovery_server
        local waited=0
        until grep -q 'lab_discovery_server started' "$STACK_LOG_DIR/lab_discovery_server.log" 2>/dev/null \
                || ! kill -0 "${STACK_PIDS[-1]}" 2>/dev/null || (( waited >= 300 )); do
            sleep 0.1; waited=$((waited + 1))
        done
    fi
}

stack_log() { echo "[$(date +%H:%M:%S)] $*" >&2; }

# Each process gets SIGTERM when the script dies, even by SIGKILL, which no trap sees: the kernel sends it
# (PR_SET_PDEATHSIG, through util-linux setpriv), so no node, and no driver holding high voltage, outlives it.
STACK_PARENT_DEATH=()
command -v setpriv > /dev/null && STACK_PARENT_DEATH=(setpriv --pdeathsig TERM --)

stack_start() {
    local name=$1; shift
    "${STACK_PARENT_DEATH[@]}" "$@" > "$STACK_LOG_DIR/$name.log" 2>&1 &
    STACK_NAMES+=("$name")
    STACK_PIDS+=($!)
    stack_log "started $name (pid $!, log $STACK_LOG_DIR/$name.log)"
}

# The camera loop's nodes (sim_node under --camera, camera_emulator, pose_tracker, mocap_tracker): SCHED_FIFO,
# as ros2_control's loop, and where DDS is kept on this machine, no shared memory, whose locks a normal-priority
# process can hold while a real-time writer waits (docs/pose_tracking.md, "Real-time scheduling").
STACK_REALTIME_PRIORITY=${STACK_REALTIME_PRIORITY:-40}
stack_realtime() {
    local name=$1 profile=${FASTRTPS_DEFAULT_PROFILES_FILE:-} environment=(); shift
    if [[ $profile == */config/dds/fastdds_localhost.xml ]]; then
        profile=${profile%.xml}_realtime.xml
        environment=(env FASTRTPS_DEFAULT_PROFILES_FILE="$profile" FASTDDS_DEFAULT_PROFILES_FILE="$profile")
    fi
    stack_start "$name" "${environment[@]}" "$@" -p "realtime_priority:=$STACK_REALTIME_PRIORITY"
}

stack_start_driver() {
    stack_start "$@" -p autostart:=true
}

stack_signal() {
    stack_log "received SIG$1: stopping"
    STACK_STOPPING=1
}

# stack_stop_all INDEX...: SIGINT to all of them at once, then SIGTERM to those still running after 5 s, then
# SIGKILL after 3 s more; then each is reaped and reported in the order given, a failure recorded. At once,
# because one after the other a 20-robot stack took 20 x a node's exit time before its last driver was off.
stack_running_any() {  # stack_running_any INDEX...: one of them still runs
    local index
    for index in "$@"; do kill -0 "${STACK_PIDS[$index]}" 2>/dev/null && return 0; done
    return 1
}

stack_stop_all() {
    local index pid waited=0 code
    for index in "$@"; do kill -INT "${STACK_PIDS[$index]}" 2>/dev/null; done
    while stack_running_any "$@" && (( waited < 50 )); do sleep 0.1; waited=$((waited + 1)); done
    if stack_running_any "$@"; then
        for index in "$@"; do
            pid=${STACK_PIDS[$index]}
            kill -0 "$pid" 2>/dev/null || continue
            stack_log "${STACK_NAMES[$index]} did not stop on SIGINT within 5 s: SIGTERM"
            kill -TERM "$pid" 2>/dev/null
        done
        waited=0
        while stack_running_any "$@" && (( waited < 30 )); do sleep 0.1; waited=$((waited + 1)); done
        for index in "$@"; do
            pid=${STACK_PIDS[$index]}
            kill -0 "$pid" 2>/dev/null && { stack_log "${STACK_NAMES[$index]}: SIGKILL"; kill -KILL "$pid" 2>/dev/null; }
        done
    fi
    for index in "$@"; do
        wait "${STACK_PIDS[$index]}" 2>/dev/null
        code=$?
        # 127: already reaped by stack_wait, whose own check recorded its status.
        if (( code != 0 && code != 127 )); then
            stack_log "${STACK_NAMES[$index]} exited with $code (log: $STACK_LOG_DIR/${STACK_NAMES[$index]}.log)"
            STACK_FAILED=1
        else
            stack_log "stopped ${STACK_NAMES[$index]}"
        fi
        STACK_PIDS[$index]=0
    done
}

stack_stop() {
    trap - EXIT
    local index drivers=() others=() servers=()
    for index in "${!STACK_NAMES[@]}"; do
        [[ ${STACK_PIDS[$index]} == 0 ]] && continue
        if [[ ${STACK_NAMES[$index]} == *driver* || ${STACK_NAMES[$index]} == fleet_host* ]]; then
            drivers+=("$index")
        elif [[ ${STACK_NAMES[$index]} == lab_discovery_server ]]; then
            servers+=("$index")  # the nodes' last words may need it
        else
            others=("$index" "${others[@]}")  # the last started first
        fi
    done
    (( ${#drivers[@]} )) && stack_stop_all "${drivers[@]}"
    (( ${#others[@]} )) && stack_stop_all "${others[@]}"
    (( ${#servers[@]} )) && stack_stop_all "${servers[@]}"
    return 0
}

# stack_alive [EXCEPT]: every process started (but EXCEPT, a finite job stack_wait_for watches itself) is still
# running; otherwise name the dead and record the failure.
stack_alive() {
    local index code except=${1:-}
    for index in "${!STACK_NAMES[@]}"; do
        [[ ${STACK_PIDS[$index]} == 0 || ${STACK_NAMES[$index]} == "$except" ]] && continue
        if ! kill -0 "${STACK_PIDS[$index]}" 2>/dev/null; then
            wait "${STACK_PIDS[$index]}"; code=$?
            stack_log "${STACK_NAMES[$index]} died (exit $code); stopping the rest. Its log: $STACK_LOG_DIR/${STACK_NAMES[$index]}.log"
            tail -n 5 "$STACK_LOG_DIR/${STACK_NAMES[$index]}.log" >&2
            STACK_PIDS[$index]=0
            STACK_FAILED=1
            return 1
        fi
    done
    return 0
}

stack_wait() {
    while (( STACK_STOPPING == 0 )) && stack_alive; do
        sleep 0.2
    done
    stack_stop
    return "$STACK_FAILED"
}

# stack_wait_for NAME: until process NAME exits, while watching the others as stack_wait does — for a finite
# job (a survey, a path) run beside the nodes. Returns 0 if NAME exited 0 and nothing else failed; the rest
# keeps running (stack_stop, or the EXIT trap, stops it).
stack_wait_for() {
    local target=$1 index code=1
    for index in "${!STACK_NAMES[@]}"; do [[ ${STACK_NAMES[$index]} == "$target" ]] && break; done
    while (( STACK_STOPPING == 0 )); do
        if ! kill -0 "${STACK_PIDS[$index]}" 2>/dev/null; then
            wait "${STACK_PIDS[$index]}"; code=$?
            STACK_PIDS[$index]=0
            (( code == 0 )) || { stack_log "$target failed (exit $code)"; STACK_FAILED=1; }
            break
        fi
        # not the target here: had it ended since the check above, it would count as a node that died
        stack_alive "$target" || break
        sleep 0.2
    done
    (( STACK_STOPPING == 1 )) && STACK_FAILED=1
    return "$STACK_FAILED"
}

# stack_live_view_hint ROOT: how to watch the stack a script started with --viz (foxglove_bridge) in Foxglove.
stack_live_view_hint() {
    cat >&2 <<VIEW
Live view: in Foxglove, open a connection (Foxglove WebSocket) to the URL foxglove_bridge prints in its log
(ws://127.0.0.1:8765 by default), then import the layout $1/config/foxglove/footpad_robot.json.
VIEW
}
