cmake_minimum_required(VERSION 3.16)
project(msg_defs C CXX)

include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/ros_wheels.cmake")

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(nav_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/DriveCommand.msg"
  "msg/GasReading.msg"
  "msg/AdcSample.msg"
  "msg/FollowProgress.msg"
  "action/FollowPath.action"
  DEPENDENCIES std_msgs nav_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()

ros_wheels_drop_missing_include_dirs()
