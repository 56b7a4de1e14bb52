cmake_minimum_required(VERSION 3.16)
project(cobot_msgs NONE)
# C and C++ are enabled here, not in project(), so that a missing compiler
# fails with CMake's own clear message at this line.
enable_language(C CXX)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)

include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/wheel_python_targets.cmake")
repoint_wheel_python_targets(std_msgs builtin_interfaces)

file(GLOB msg_files RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS "msg/*.msg")
list(SORT msg_files)

rosidl_generate_interfaces(${PROJECT_NAME}
  ${msg_files}
  DEPENDENCIES std_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
