<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>ur_msgs</name>
  <version>0.1.0</version>
  <description>The part of ur_msgs (Universal Robots IO and speed slider interfaces) that the cobot cell uses: Digital, Analog, IOStates, SetIO, SetSpeedSliderFraction. Written field for field after ur_msgs 2.5.0 (BSD-3-Clause, ros-industrial/ur_msgs), so that type names and type hashes equal the released package's.</description>
  <maintainer email="maintainers@users.noreply.github.com">cobot_safety maintainers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>

  <depend>service_msgs</depend>

  <exec_depend>rosidl_default_runtime</exec_depend>

  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
