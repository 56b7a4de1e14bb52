<?xml version="1.0"?>
<!-- A UR10-like 6-DOF arm for the cobot_safety twin, written for this project.
     Kinematics: the public UR10 dimensions (d1 0.1273, a2 0.612, a3 0.5723,
     d4 0.163941, d5 0.1157, d6 0.0922); joints named as the UR ROS driver
     names them. Collision shapes are primitives only (cylinders and spheres):
     pybullet ray casts against meshes are about 20 times slower. A simple
     gripper is fixed to tool0; tcp is the point between its fingers. -->
<robot name="ur10_twin">
  <material name="blue"><color rgba="0.25 0.45 0.8 1"/></material>
  <material name="grey"><color rgba="0.6 0.6 0.6 1"/></material>
  <material name="dark"><color rgba="0.2 0.2 0.2 1"/></material>

  <link name="base_link">
    <inertial><mass value="4.0"/><inertia ixx="0.006" iyy="0.006" izz="0.011" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.04"/><geometry><cylinder radius="0.09" length="0.08"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.04"/><geometry><cylinder radius="0.09" length="0.08"/></geometry></collision>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.1273" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" effort="330" velocity="2.094"/>
  </joint>
  <link name="shoulder_link">
    <inertial><mass value="7.778"/><inertia ixx="0.0314" iyy="0.0314" izz="0.0219" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0.05 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.078" length="0.2"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="0 0.05 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.078" length="0.2"/></geometry></collision>
  </link>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0.220941 0" rpy="0 1.570796 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="330" velocity="2.094"/>
  </joint>
  <link name="upper_arm_link">
    <inertial><origin xyz="0 0 0.306"/><mass value="12.93"/><inertia ixx="0.421" iyy="0.421" izz="0.0364" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.306"/><geometry><cylinder radius="0.06" length="0.612"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.306"/><geometry><cylinder radius="0.06" length="0.612"/></geometry></collision>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="0 -0.1719 0.612" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="150" velocity="3.142"/>
  </joint>
  <link name="forearm_link">
    <inertial><origin xyz="0 0 0.286"/><mass value="3.87"/><inertia ixx="0.111" iyy="0.111" izz="0.0109" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.286"/><geometry><cylinder radius="0.05" length="0.5723"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.286"/><geometry><cylinder radius="0.05" length="0.5723"/></geometry></collision>
  </link>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="0 0 0.5723" rpy="0 1.570796 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="54" velocity="3.142"/>
  </joint>
  <link name="wrist_1_link">
    <inertial><mass value="1.96"/><inertia ixx="0.0051" iyy="0.0051" izz="0.0055" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0.06 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.046" length="0.12"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="0 0.06 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.046" length="0.12"/></geometry></collision>
  </link>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 0.1149 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" effort="54" velocity="3.142"/>
  </joint>
  <link name="wrist_2_link">
    <inertial><mass value="1.96"/><inertia ixx="0.0051" iyy="0.0051" izz="0.0055" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.06"/><geometry><cylinder radius="0.046" length="0.12"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="0 0 0.06"/><geometry><cylinder radius="0.046" length="0.12"/></geometry></collision>
  </link>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0 0.1157" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="54" velocity="3.142"/>
  </joint>
  <link name="wrist_3_link">
    <inertial><mass value="0.202"/><inertia ixx="0.0005" iyy="0.0005" izz="0.0005" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0.06 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.045" length="0.06"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0.06 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.045" length="0.06"/></geometry></collision>
  </link>

  <joint name="tool0_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/><child link="tool0"/>
    <origin xyz="0 0.0922 0" rpy="-1.570796 0 0"/>
  </joint>
  <link name="tool0">
    <inertial><origin xyz="0 0 0.06"/><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.06"/><geometry><cylinder radius="0.035" length="0.12"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.06"/><geometry><cylinder radius="0.035" length="0.12"/></geometry></collision>
  </link>

  <joint name="tcp_fixed_joint" type="fixed">
    <parent link="tool0"/><child link="tcp"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
  </joint>
  <link name="tcp">
    <inertial><mass value="0.01"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><sphere radius="0.025"/></geometry><material name="dark"/></visual>
    <collision><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
</robot>
