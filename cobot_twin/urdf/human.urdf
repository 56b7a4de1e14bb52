<?xml version="1.0"?>
<!-- A kinematic human operator for the cobot_safety twin, written for this
     project: legs, torso, head and two arms of primitives, standing on the
     floor. The planar base joints (base_x, base_y, base_yaw) place the person
     in the cell; the arm joints reach. In the base frame the person faces +x,
     the right arm is on the -y side. Every joint is published in the humans'
     JointState, so any node can rebuild the pose. The right arm's joint
     origins are read by cobot_twin.core.human for its inverse kinematics. -->
<robot name="human_operator">
  <material name="skin"><color rgba="0.9 0.75 0.6 1"/></material>
  <material name="shirt"><color rgba="0.85 0.45 0.1 1"/></material>
  <material name="trousers"><color rgba="0.15 0.2 0.35 1"/></material>

  <link name="world_anchor"><inertial><mass value="0.01"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="base_x" type="prismatic">
    <parent link="world_anchor"/><child link="base_x_link"/><axis xyz="1 0 0"/>
    <limit lower="-20" upper="20" effort="1000" velocity="3"/>
  </joint>
  <link name="base_x_link"><inertial><mass value="0.01"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="base_y" type="prismatic">
    <parent link="base_x_link"/><child link="base_y_link"/><axis xyz="0 1 0"/>
    <limit lower="-20" upper="20" effort="1000" velocity="3"/>
  </joint>
  <link name="base_y_link"><inertial><mass value="0.01"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="base_yaw" type="continuous">
    <parent link="base_y_link"/><child link="pelvis"/><axis xyz="0 0 1"/>
    <limit effort="1000" velocity="6"/>
  </joint>

  <link name="pelvis">
    <inertial><origin xyz="0 0 0.9"/><mass value="40"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0.1 0.43"/><geometry><cylinder radius="0.07" length="0.86"/></geometry><material name="trousers"/></visual>
    <visual><origin xyz="0 -0.1 0.43"/><geometry><cylinder radius="0.07" length="0.86"/></geometry><material name="trousers"/></visual>
    <visual><origin xyz="0 0 1.15"/><geometry><box size="0.24 0.4 0.58"/></geometry><material name="shirt"/></visual>
    <visual><origin xyz="0 0 1.6"/><geometry><sphere radius="0.11"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0.1 0.43"/><geometry><cylinder radius="0.07" length="0.86"/></geometry></collision>
    <collision><origin xyz="0 -0.1 0.43"/><geometry><cylinder radius="0.07" length="0.86"/></geometry></collision>
    <collision><origin xyz="0 0 1.15"/><geometry><box size="0.24 0.4 0.58"/></geometry></collision>
    <collision><origin xyz="0 0 1.6"/><geometry><sphere radius="0.11"/></geometry></collision>
  </link>

  <joint name="r_shoulder_yaw" type="revolute">
    <parent link="pelvis"/><child link="r_shoulder"/><origin xyz="0 -0.25 1.4"/><axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="100" velocity="4"/>
  </joint>
  <link name="r_shoulder"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="r_shoulder"/><child link="r_upper_arm"/><axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="100" velocity="4"/>
  </joint>
  <link name="r_upper_arm">
    <inertial><origin xyz="0 0 -0.165"/><mass value="2"/><inertia ixx="0.02" iyy="0.02" izz="0.002" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.165"/><geometry><cylinder radius="0.045" length="0.33"/></geometry><material name="shirt"/></visual>
    <collision><origin xyz="0 0 -0.165"/><geometry><cylinder radius="0.045" length="0.33"/></geometry></collision>
  </link>
  <joint name="r_elbow" type="revolute">
    <parent link="r_upper_arm"/><child link="r_forearm"/><origin xyz="0 0 -0.33"/><axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="0.05" effort="100" velocity="4"/>
  </joint>
  <link name="r_forearm">
    <inertial><origin xyz="0 0 -0.145"/><mass value="1.5"/><inertia ixx="0.01" iyy="0.01" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.145"/><geometry><cylinder radius="0.04" length="0.29"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0 -0.145"/><geometry><cylinder radius="0.04" length="0.29"/></geometry></collision>
  </link>
  <joint name="r_wrist" type="fixed">
    <parent link="r_forearm"/><child link="r_hand"/><origin xyz="0 0 -0.34"/>
  </joint>
  <link name="r_hand">
    <inertial><mass value="0.4"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><sphere radius="0.05"/></geometry><material name="skin"/></visual>
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>

  <joint name="l_shoulder_yaw" type="revolute">
    <parent link="pelvis"/><child link="l_shoulder"/><origin xyz="0 0.25 1.4"/><axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="100" velocity="4"/>
  </joint>
  <link name="l_shoulder"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="l_shoulder_pitch" type="revolute">
    <parent link="l_shoulder"/><child link="l_upper_arm"/><axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="100" velocity="4"/>
  </joint>
  <link name="l_upper_arm">
    <inertial><origin xyz="0 0 -0.165"/><mass value="2"/><inertia ixx="0.02" iyy="0.02" izz="0.002" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.165"/><geometry><cylinder radius="0.045" length="0.33"/></geometry><material name="shirt"/></visual>
    <collision><origin xyz="0 0 -0.165"/><geometry><cylinder radius="0.045" length="0.33"/></geometry></collision>
  </link>
  <joint name="l_elbow" type="revolute">
    <parent link="l_upper_arm"/><child link="l_forearm"/><origin xyz="0 0 -0.33"/><axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="0.05" effort="100" velocity="4"/>
  </joint>
  <link name="l_forearm">
    <inertial><origin xyz="0 0 -0.145"/><mass value="1.5"/><inertia ixx="0.01" iyy="0.01" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.145"/><geometry><cylinder radius="0.04" length="0.29"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0 -0.145"/><geometry><cylinder radius="0.04" length="0.29"/></geometry></collision>
  </link>
  <joint name="l_wrist" type="fixed">
    <parent link="l_forearm"/><child link="l_hand"/><origin xyz="0 0 -0.34"/>
  </joint>
  <link name="l_hand">
    <inertial><mass value="0.4"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><sphere radius="0.05"/></geometry><material name="skin"/></visual>
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
</robot>
