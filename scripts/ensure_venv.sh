#!/usr/bin/env bash
# Makes .venv in the checkout hold everything footpad_robot needs, installing only what is missing or changed:
# the pinned wheels of requirements.txt, the msg_defs interfaces (built with CMake against those wheels), tf2_msgs
# where the environment has none, and the package itself (non-editable, so its data files reach the ament
# index). Each step records a hash of its inputs in .venv/.footpad_stamps, so a second run with nothing
# changed takes about a second.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
venv="$root/.venv"
stamps="$venv/.footpad_stamps"

find_python() {
    # The ROS 2 Jazzy wheels on PyPI are built for CPython 3.11.
    local candidate
    for candidate in "${PYTHON:-}" python3.11 python3; do
        [[ -n $candidate ]] && command -v "$candidate" >/dev/null 2>&1 || continue
        if "$candidate" -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11))' 2>/dev/null; then
            echo "$candidate"; return 0
        fi
    done
    echo "ensure_venv: need Python 3.11 (the ROS 2 Jazzy wheels are cp311); set PYTHON=/path/to/python3.11" >&2
    return 1
}

inputs_hash() {
    (cd "$root" && find "$@" -type f ! -path '*/__pycache__/*' ! -path '*/build/*' ! -name '*.pyc' -print0 \
        | sort -z | xargs -0 sha1sum) | sha1sum | cut -d' ' -f1
}

step() {  # step NAME HASH COMMAND...: run COMMAND unless NAME last ran with the same HASH
    local name=$1 hash=$2; shift 2
    if [[ -f "$stamps/$name" && "$(cat "$stamps/$name")" == "$hash" ]]; then
        return 0
    fi
    echo "ensure_venv: installing $name ..." >&2
    local started=$SECONDS
    "$@"
    echo "$hash" > "$stamps/$name"
    echo "ensure_venv: $name done in $((SECONDS - started)) s" >&2
}

if [[ ! -x "$venv/bin/python" ]]; then
    python=$(find_python)
    echo "ensure_venv: creating $venv with $python" >&2
    "$python" -m venv "$venv"
fi
mkdir -p "$stamps"
pip=("$venv/bin/python" -m pip --disable-pip-version-check -q)
# The interface packages build with CMake's Makefiles, one compiler at a time unless told: use every core.
export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}
cd "$root"
# uv installs the pinned wheels in well under half pip's time (about 25 s against 58 s with empty caches on
# this project's 2-core machines), byte-compiled as pip does: these machines set PYTHONDONTWRITEBYTECODE=1, so
# a module not compiled at install is compiled again at every import (without it every node started 0.7-1.2 s
# slower and the suite took 100 s longer). pip installs uv itself (its pin is in requirements.txt) and stays
# the fallback: uv reads its own UV_* settings, not pip's configuration, so an index only pip is set up for is
# still reached.
install_requirements() {
    if "${pip[@]}" install "$(grep -E '^uv==' requirements.txt)" &&
        "$venv/bin/uv" pip install --quiet --compile-bytecode --python "$venv/bin/python" -r requirements.txt; then
        return 0
    fi
    echo "ensure_venv: uv could not install requirements.txt; installing with pip" >&2
    "${pip[@]}" install -r requirements.txt
}
# The stamp names the way of installing too: a venv of the uv install before it byte-compiled is redone once.
step requirements "$(inputs_hash requirements.txt) uv --compile-bytecode" install_requirements
step msg_defs "$(inputs_hash msg_defs)" \
    "${pip[@]}" install --no-build-isolation --no-deps --force-reinstall ./msg_defs
# tf2_msgs has no Jazzy wheel: build it from its definition (third_party/tf2_msgs) only where the environment
# has none, so a ROS install or a future wheel keeps its own.
if [[ -f "$stamps/tf2_msgs" ]] || ! "$venv/bin/python" -c 'import tf2_msgs.msg' 2>/dev/null; then
    step tf2_msgs "$(inputs_hash third_party/tf2_msgs msg_defs/cmake)" \
        "${pip[@]}" install --no-build-isolation --no-deps --force-reinstall ./third_party/tf2_msgs
fi
step footpad_robot "$(inputs_hash setup.py setup.cfg package.xml resource footpad_robot robot_sim robot_control \
    robot_driver config scripts)" \
    "${pip[@]}" install --no-build-isolation --no-deps --force-reinstall .
# A reinstall empties numba's cache beside the installed modules: fill it now, not at the first node start
# (from / so that the installed modules, not the checkout's, are the ones compiled).
warm_numba_cache() { (cd / && AMENT_PREFIX_PATH="$venv" "$venv/bin/python" -m robot_sim.warm_up); }
step numba_cache "$(cat "$stamps/footpad_robot")" warm_numba_cache
