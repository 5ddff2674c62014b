# Source this file (bash): the environment every footpad_robot process runs in from this checkout.
# - the venv's Python and console scripts first on PATH;
# - AMENT_PREFIX_PATH at the venv, so ament_index_python (and `ros2 run`, where installed) find the package;
# - DDS by FOOTPAD_DDS (README, "DDS"):
#     localhost (default)  kept on this machine by config/dds/fastdds_localhost.xml (UDP on 127.0.0.1 only,
#                          unicast discovery, shared memory);
#     lab                  the secured lab network: TLS to the lab's hosts only, through the lab's discovery
#                          server; set FOOTPAD_LAB_CERTS and FOOTPAD_LAB_SERVER, and FOOTPAD_LAB_SERVE=1 on the
#                          host whose scripts run the server (docs/lab_network.md);
#     network              Fast DDS' defaults, open to the whole LAN: only on a trusted, isolated network.
_footpad_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export VIRTUAL_ENV="$_footpad_root/.venv"
case ":$PATH:" in *":$VIRTUAL_ENV/bin:"*) ;; *) export PATH="$VIRTUAL_ENV/bin:$PATH" ;; esac
case ":${AMENT_PREFIX_PATH:-}:" in
    *":$VIRTUAL_ENV:"*) ;;
    *) export AMENT_PREFIX_PATH="$VIRTUAL_ENV${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}" ;;
esac
export RMW_IMPLEMENTATION=rmw_fastrtps_cpp
_footpad_dds=${FOOTPAD_DDS:-localhost}
if [[ $_footpad_dds != @(localhost|lab|network) ]]; then
    echo "ros_env.sh: FOOTPAD_DDS=$_footpad_dds is none of localhost, lab, network; DDS stays on this machine" >&2
    _footpad_dds=localhost
fi
# footpad_robot.lab_network checks the lab settings and this host's certificate set and prints the exports; on
# any problem it says which, and DDS stays on this machine.
if [[ $_footpad_dds == lab ]] && ! _footpad_lab_exports=$("$VIRTUAL_ENV/bin/python" -m footpad_robot.lab_network); then
    echo "ros_env.sh: FOOTPAD_DDS=lab not applied; DDS stays on this machine (docs/lab_network.md)" >&2
    _footpad_dds=localhost
fi
if [[ $_footpad_dds == localhost ]]; then
    # Fast DDS 2.x (Jazzy) reads FASTRTPS_DEFAULT_PROFILES_FILE; 3.x reads FASTDDS_DEFAULT_PROFILES_FILE.
    export FASTDDS_DEFAULT_PROFILES_FILE="$_footpad_root/config/dds/fastdds_localhost.xml"
    export FASTRTPS_DEFAULT_PROFILES_FILE="$FASTDDS_DEFAULT_PROFILES_FILE"
    # Measured here (ss -uanp): with ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST the rmw adds sockets on 0.0.0.0
    # and on the LAN address next to the profile's; SYSTEM_DEFAULT leaves the transports to the profile alone,
    # and every socket then stays on 127.0.0.1.
    export ROS_AUTOMATIC_DISCOVERY_RANGE=SYSTEM_DEFAULT
elif [[ $_footpad_dds == lab ]]; then
    eval "$_footpad_lab_exports"
else
    unset FASTDDS_DEFAULT_PROFILES_FILE FASTRTPS_DEFAULT_PROFILES_FILE
    export ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET
fi
# The lab's OpenSSL configuration, left behind by an earlier FOOTPAD_DDS=lab in this shell, goes with it.
[[ $_footpad_dds != lab && ${OPENSSL_CONF:-} == */config/dds/openssl_lab.cnf ]] && unset OPENSSL_CONF
unset _footpad_root _footpad_dds _footpad_lab_exports
