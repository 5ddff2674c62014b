<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>footpad_robot</name>
  <version>0.1.0</version>
  <description>
    ROS 2 software for the insect-scale soft robot with electrostatic footpads (Liang et al., Sci. Robot. 2021):
    simulator of the paper's dynamics, cmd_vel controller with a fitted turning-radius lookup, high-voltage
    driver with one safety gate, MiCS-5524 gas sensing and the leak survey.
  </description>
  <maintainer email="footpad-robot@example.com">footpad_robot developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>lifecycle_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>msg_defs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>action_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-serial</exec_depend>
  <exec_depend>python3-pyvisa</exec_depend>
  <exec_depend>python3-pyvisa-py</exec_depend>
  <exec_depend>python3-usb</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>python3-numba</exec_depend>
  <exec_depend>mcap-ros2-support</exec_depend>  <!-- rosdep key (pip); it brings mcap -->
  <exec_depend>python-cobs-pip</exec_depend>  <!-- rosdep key of the PyPI package cobs -->
  <!-- crc (PyPI) has no rosdep key: it comes from requirements.txt (pip install -r requirements.txt) -->
  <exec_depend>python3-cryptography</exec_depend>
  <exec_depend>rmw_fastrtps_cpp</exec_depend>
  <!-- robot_driver/pose: camera tracking (cv2.aruco), its velocity filter, motion capture (pip: requirements.txt) -->
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-filterpy-pip</exec_depend>  <!-- the rosdep key (pip) -->
  <exec_depend>builtin_interfaces</exec_depend>
  <!-- foxglove-sdk (PyPI; foxglove_bridge) has no rosdep key: it comes from requirements.txt -->

  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
  <!-- rosbags and websockets (PyPI, tests only) come from requirements.txt -->

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
