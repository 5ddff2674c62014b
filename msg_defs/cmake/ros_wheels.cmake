# Building an interface package against the ROS 2 wheels from PyPI as well as on a full ROS 2 install.
# Included by msg_defs and third_party/tf2_msgs before their find_package calls; each calls
# ros_wheels_drop_missing_include_dirs() after ament_package().

if(DEFINED SKBUILD)
  # Built by `pip install ./<package>` (scikit-build-core) against the ROS 2 wheels: their CMake files
  # live under the prefix that holds the ament_package module, which is also the ament prefix.
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" -c
      "import ament_package, pathlib; print(pathlib.Path(ament_package.__file__).resolve().parents[4])"
    OUTPUT_VARIABLE _ros_wheels_prefix OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  list(PREPEND CMAKE_PREFIX_PATH "${_ros_wheels_prefix}")
  set(ENV{AMENT_PREFIX_PATH} "${_ros_wheels_prefix}:$ENV{AMENT_PREFIX_PATH}")
  # The generated Python package goes to site-packages, everything else to the environment's prefix.
  set(PYTHON_INSTALL_DIR "${SKBUILD_PLATLIB_DIR}")
endif()

# The ROS 2 wheels on PyPI export include directories of the machine they were built on
# (/opt/python/cp311-cp311/...). CMake refuses imported targets whose include directories do not
# exist, so drop those entries; on a normal ROS install every directory exists and nothing changes.
function(ros_wheels_drop_missing_include_dirs)
  get_property(_imported_targets DIRECTORY PROPERTY IMPORTED_TARGETS)
  foreach(_target IN LISTS _imported_targets)
    get_target_property(_dirs ${_target} INTERFACE_INCLUDE_DIRECTORIES)
    if(_dirs)
      set(_existing "")
      foreach(_dir IN LISTS _dirs)
        if(EXISTS "${_dir}" OR _dir MATCHES "^\\$<")
          list(APPEND _existing "${_dir}")
        endif()
      endforeach()
      set_target_properties(${_target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_existing}")
    endif()
  endforeach()
endfunction()
