<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>ur_dashboard_msgs</name>
  <version>0.1.0</version>
  <description>The part of ur_dashboard_msgs (Universal Robots status messages) that the cobot cell uses: SafetyMode, RobotMode. Written field for field after ur_dashboard_msgs 3.8.0 (BSD-3-Clause, UniversalRobots/Universal_Robots_ROS2_Driver, jazzy branch), so that type names and type hashes equal the released package's.</description>
  <maintainer email="maintainers@users.noreply.github.com">cobot_safety maintainers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>

  <exec_depend>rosidl_default_runtime</exec_depend>

  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
