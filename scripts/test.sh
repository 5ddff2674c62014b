#!/usr/bin/env bash
# The test command: sets up .venv if anything is missing, then runs the whole pytest suite (extra arguments
# go to pytest). DDS stays on loopback, on a ROS domain of its own per run (test/conftest.py).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/ensure_venv.sh"
source "$root/scripts/ros_env.sh"
cd "$root"
exec python -m pytest "$@"
