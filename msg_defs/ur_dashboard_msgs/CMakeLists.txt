cmake_minimum_required(VERSION 3.16)
project(ur_dashboard_msgs NONE)
# The subset of ur_dashboard_msgs (UniversalRobots/Universal_Robots_ROS2_Driver)
# that the cell uses, field for field as the released package, so that type
# names and hashes are the driver's.
enable_language(C CXX)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

include("${CMAKE_CURRENT_SOURCE_DIR}/../cmake/wheel_python_targets.cmake")
repoint_wheel_python_targets()

rosidl_generate_interfaces(${PROJECT_NAME}
  msg/RobotMode.msg
  msg/SafetyMode.msg
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
