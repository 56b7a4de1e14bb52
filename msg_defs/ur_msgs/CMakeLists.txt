cmake_minimum_required(VERSION 3.16)
project(ur_msgs NONE)
# The subset of ur_msgs (ros-industrial/ur_msgs) that the cell uses, field for
# field as the released package, so that type names and hashes are the driver's.
enable_language(C CXX)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
# Services depend on service_msgs; rosidl finds it itself, but too late for
# the re-pointing below.
find_package(service_msgs REQUIRED)

include("${CMAKE_CURRENT_SOURCE_DIR}/../cmake/wheel_python_targets.cmake")
repoint_wheel_python_targets(service_msgs builtin_interfaces)

rosidl_generate_interfaces(${PROJECT_NAME}
  msg/Analog.msg
  msg/Digital.msg
  msg/IOStates.msg
  srv/SetIO.srv
  srv/SetSpeedSliderFraction.srv
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
