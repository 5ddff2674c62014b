#!/usr/bin/env bash
# The main job (for now): start the simulated robot's nodes for a few seconds and stop them cleanly.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/ensure_venv.sh"
source "$root/scripts/ros_env.sh"
pids=()
for node in sim_node driver_node controller_node gas_sensor_node; do
    "$node" --ros-args --params-file "$root/config/$node.yaml" &
    pids+=($!)
done
sleep "${DEMO_SECONDS:-5}"
kill -INT "${pids[@]}"
wait "${pids[@]}"
