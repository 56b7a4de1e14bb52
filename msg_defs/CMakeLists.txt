cmake_minimum_required(VERSION 3.16)
project(cobot_msgs NONE)
# C and C++ are enabled here, not in project(), so that a missing compiler
# fails with CMake's own clear message at this line.
enable_language(C CXX)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)

# The PyPI wheels of ROS 2 were built in a manylinux container: their
# <pkg>__rosidl_generator_py imported targets carry that container's Python
# and numpy include directories, which do not exist here. Re-point them at
# the interpreter we build for (the venv's), instead of editing installed files.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development NumPy)
foreach(dep IN ITEMS std_msgs builtin_interfaces)
  set(target "${dep}::${dep}__rosidl_generator_py")
  if(TARGET "${target}")
    set_target_properties("${target}" PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${Python3_INCLUDE_DIRS};${Python3_NumPy_INCLUDE_DIRS}")
  endif()
endforeach()

file(GLOB msg_files RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS "msg/*.msg")
list(SORT msg_files)

rosidl_generate_interfaces(${PROJECT_NAME}
  ${msg_files}
  DEPENDENCIES std_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
