# Source this file (bash): the environment every footpad_robot process runs in from this checkout.
# - the venv's Python and console scripts first on PATH;
# - AMENT_PREFIX_PATH at the venv, so ament_index_python (and `ros2 run`, where installed) find the package;
# - DDS kept on this machine by the Fast DDS profile in config/dds (UDP on 127.0.0.1 only, unicast discovery,
#   shared memory). A lab that must reach robots on its network sets FOOTPAD_DDS=network before sourcing.
_footpad_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export VIRTUAL_ENV="$_footpad_root/.venv"
case ":$PATH:" in *":$VIRTUAL_ENV/bin:"*) ;; *) export PATH="$VIRTUAL_ENV/bin:$PATH" ;; esac
case ":${AMENT_PREFIX_PATH:-}:" in
    *":$VIRTUAL_ENV:"*) ;;
    *) export AMENT_PREFIX_PATH="$VIRTUAL_ENV${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}" ;;
esac
export RMW_IMPLEMENTATION=rmw_fastrtps_cpp
if [[ "${FOOTPAD_DDS:-localhost}" == localhost ]]; then
    # Fast DDS 2.x (Jazzy) reads FASTRTPS_DEFAULT_PROFILES_FILE; 3.x reads FASTDDS_DEFAULT_PROFILES_FILE.
    export FASTDDS_DEFAULT_PROFILES_FILE="$_footpad_root/config/dds/fastdds_localhost.xml"
    export FASTRTPS_DEFAULT_PROFILES_FILE="$FASTDDS_DEFAULT_PROFILES_FILE"
    # Measured here (ss -uanp): with ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST the rmw adds sockets on 0.0.0.0
    # and on the LAN address next to the profile's; SYSTEM_DEFAULT leaves the transports to the profile alone,
    # and every socket then stays on 127.0.0.1.
    export ROS_AUTOMATIC_DISCOVERY_RANGE=SYSTEM_DEFAULT
else
    unset FASTDDS_DEFAULT_PROFILES_FILE FASTRTPS_DEFAULT_PROFILES_FILE
    export ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET
fi
unset _footpad_root
