<?xml version="1.0"?>
<robot name="demo_arm">
  <link name="world"/>
  <joint name="world_joint" type="fixed"><parent link="world"/><child link="base_link"/></joint>
  <link name="base_link">
    <visual><geometry><mesh filename="package://demo_arm_description/meshes/base.stl"/></geometry></visual>
    <collision><origin xyz="0 0 0.04"/><geometry><cylinder radius="0.075" length="0.08"/></geometry></collision>
    <inertial><mass value="4.0"/><inertia ixx="0.0044" ixy="0" ixz="0" iyy="0.0044" iyz="0" izz="0.0072"/></inertial>
  </link>
  <link name="base"/>
  <joint name="base_link-base_fixed_joint" type="fixed"><parent link="base_link"/><child link="base"/>
    <origin rpy="0 0 3.141592653589793"/></joint>
  <link name="shoulder_link">
    <collision><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision>
    <inertial><mass value="3.7"/><inertia ixx="0.0103" ixy="0" ixz="0" iyy="0.0103" iyz="0" izz="0.0067"/></inertial>
  </link>
  <joint name="shoulder_pan_joint" type="revolute"><parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.089159"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150.0" velocity="3.15"/></joint>
  <link name="upper_arm_link">
    <collision><origin xyz="0 0 0.2125"/><geometry><cylinder radius="0.05" length="0.34"/></geometry></collision>
    <inertial><origin xyz="0 0 0.28"/><mass value="8.393"/><inertia ixx="0.2269" ixy="0" ixz="0" iyy="0.2269" iyz="0" izz="0.0151"/></inertial>
  </link>
  <joint name="shoulder_lift_joint" type="revolute"><parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0.13585 0" rpy="0 1.5707963267948966 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150.0" velocity="3.15"/></joint>
  <link name="forearm_link">
    <collision><origin xyz="0 0 0.196"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision>
    <inertial><origin xyz="0 0 0.25"/><mass value="2.275"/><inertia ixx="0.0312" ixy="0" ixz="0" iyy="0.0312" iyz="0" izz="0.0041"/></inertial>
  </link>
  <joint name="elbow_joint" type="revolute"><parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="0 -0.1197 0.425"/><axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="150.0" velocity="3.15"/></joint>
  <link name="wrist_1_link">
    <visual><geometry><mesh filename="package://demo_arm_description/meshes/wrist.stl"/></geometry></visual>
    <collision><geometry><mesh filename="package://demo_arm_description/meshes/wrist.stl"/></geometry></collision>
    <inertial><mass value="1.219"/><inertia ixx="0.0026" ixy="0" ixz="0" iyy="0.0026" iyz="0" izz="0.0022"/></inertial>
  </link>
  <joint name="wrist_1_joint" type="revolute"><parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="0 0 0.39225" rpy="0 1.5707963267948966 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.2"/></joint>
  <link name="wrist_2_link">
    <visual><geometry><mesh filename="package://demo_arm_description/meshes/wrist.stl"/></geometry></visual>
    <collision><geometry><mesh filename="package://demo_arm_description/meshes/wrist.stl"/></geometry></collision>
    <inertial><mass value="1.219"/><inertia ixx="0.0026" ixy="0" ixz="0" iyy="0.0026" iyz="0" izz="0.0022"/></inertial>
  </link>
  <joint name="wrist_2_joint" type="revolute"><parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 0.093 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.2"/></joint>
  <link name="wrist_3_link">
    <visual><geometry><mesh filename="package://demo_arm_description/meshes/flange.stl"/></geometry></visual>
    <collision><geometry><mesh filename="package://demo_arm_description/meshes/flange.stl"/></geometry></collision>
    <inertial><mass value="0.1879"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
  <joint name="wrist_3_joint" type="revolute"><parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.2"/></joint>
  <link name="ee_link"/>
  <joint name="ee_fixed_joint" type="fixed"><parent link="wrist_3_link"/><child link="ee_link"/>
    <origin xyz="0 0.0823 0" rpy="0 0 1.5707963267948966"/></joint>
  <link name="tool0"/>
  <joint name="wrist_3_link-tool0_fixed_joint" type="fixed"><parent link="wrist_3_link"/><child link="tool0"/>
    <origin xyz="0 0.0823 0" rpy="-1.5707963267948966 0 0"/></joint>
  <link name="hand">
    <visual><origin xyz="0 0 0.015"/><geometry><mesh filename="package://demo_arm_description/meshes/hand.stl"/></geometry></visual>
    <collision><origin xyz="0 0 0.015"/><geometry><mesh filename="package://demo_arm_description/meshes/hand.stl"/></geometry></collision>
  </link>
  <joint name="hand_joint" type="fixed"><parent link="tool0"/><child link="hand"/></joint>
  <link name="left_finger">
    <visual><origin xyz="0 0 0.045"/><geometry><mesh filename="package://demo_arm_description/meshes/finger.stl"/></geometry></visual>
    <collision><origin xyz="0 0 0.045"/><geometry><mesh filename="package://demo_arm_description/meshes/finger.stl"/></geometry></collision>
  </link>
  <link name="right_finger">
    <visual><origin xyz="0 0 0.045"/><geometry><mesh filename="package://demo_arm_description/meshes/finger.stl"/></geometry></visual>
    <collision><origin xyz="0 0 0.045"/><geometry><mesh filename="package://demo_arm_description/meshes/finger.stl"/></geometry></collision>
  </link>
  <joint name="left_finger_joint" type="prismatic"><parent link="hand"/><child link="left_finger"/>
    <origin xyz="0 0.01 0"/><axis xyz="0 1 0"/><limit lower="0" upper="0.02" effort="20" velocity="0.1"/></joint>
  <joint name="right_finger_joint" type="prismatic"><parent link="hand"/><child link="right_finger"/>
    <origin xyz="0 -0.01 0"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.02" effort="20" velocity="0.1"/>
    <mimic joint="left_finger_joint"/></joint>
</robot>
