# The PyPI wheels of ROS 2 were built in a manylinux container: their
# <pkg>__rosidl_generator_py imported targets carry that container's Python
# and numpy include directories, which do not exist here. Re-point them at
# the interpreter we build for (the venv's), instead of editing installed files.
# Call after find_package() of every dependency, with the interface packages
# whose generated Python the package's own generated Python links against.
function(repoint_wheel_python_targets)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development NumPy)
  foreach(dep IN LISTS ARGN)
    set(target "${dep}::${dep}__rosidl_generator_py")
    if(TARGET "${target}")
      set_target_properties("${target}" PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${Python3_INCLUDE_DIRS};${Python3_NumPy_INCLUDE_DIRS}")
    endif()
  endforeach()
endfunction()
