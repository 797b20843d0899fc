<?xml version="1.0"?>
<!-- A test robot written the way public arm descriptions are: an iiwa 14-class arm (KUKA's
     published link lengths and datasheet limits, the community description's masses), several
     overlapping collision spheres per link, a pair of wrist links whose spheres overlap at rest
     (link 5's cover past J6 and the flange, while J6 is within 22 deg of straight; filtered by a
     vendor tag here and by the SRDF beside it), no hand (the flange is the
     end-effector), visual meshes under package:// and gazebo and transmission tags. -->
<robot name="iiwa_spheres" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="world"/>
  <joint name="world_joint" type="fixed"><parent link="world"/><child link="iiwa_link_0"/><origin xyz="0 0 0" rpy="0 0 0"/></joint>
  <link name="iiwa_link_0">
    <inertial><origin xyz="-0.1 0 0.07" rpy="0 0 0"/><mass value="5"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://iiwa_spheres/meshes/link_0.stl"/></geometry><material name="orange"><color rgba="1 0.42 0.04 1"/></material></visual>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><sphere radius="0.11"/></geometry></collision>
    <collision><origin xyz="-0.08 0 0.08" rpy="0 0 0"/><geometry><sphere radius="0.09"/></geometry></collision>
    <collision><origin xyz="0 0 0.14" rpy="0 0 0"/><geometry><sphere radius="0.09"/></geometry></collision>
  </link>
  <gazebo reference="iiwa_link_0"><material>Gazebo/Orange</material><mu1>0.2</mu1><mu2>0.2</mu2></gazebo>
  <link name="iiwa_link_1">
    <inertial><origin xyz="0 -0.03 0.12" rpy="0 0 0"/><mass value="4"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.09" iyz="0" izz="0.02"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://iiwa_spheres/meshes/link_1.stl"/></geometry><material name="orange"><color rgba="1 0.42 0.04 1"/></material></visual>
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><sphere radius="0.09"/></geometry></collision>
    <collision><origin xyz="0 -0.03 0.12" rpy="0 0 0"/><geometry><sphere radius="0.09"/></geometry></collision>
    <collision><origin xyz="0 0 0.2" rpy="0 0 0"/><geometry><sphere radius="0.09"/></geometry></collision>
  </link>
  <gazebo reference="iiwa_link_1"><material>Gazebo/Orange</material><mu1>0.2</mu1><mu2>0.2</mu2></gazebo>
  <link name="iiwa_link_2">
    <inertial><origin xyz="0.0003 0.059 0.042" rpy="0 0 0"/><mass value="4"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.018" iyz="0" izz="0.044"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://iiwa_spheres/meshes/link_2.stl"/></geometry><material name="orange"><color rgba="1 0.42 0.04 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.095"/></geometry></collision>
    <collision><origin xyz="0 0.07 0.03" rpy="0 0 0"/><geometry><sphere radius="0.085"/></geometry></collision>
    <collision><origin xyz="0 0.15 0" rpy="0 0 0"/><geometry><sphere radius="0.08"/></geometry></collision>
  </link>
  <gazebo reference="iiwa_link_2"><material>Gazebo/Orange</material><mu1>0.2</mu1><mu2>0.2</mu2></gazebo>
  <link name="iiwa_link_3">
    <inertial><origin xyz="0 0.03 0.13" rpy="0 0 0"/><mass value="3"/><inertia ixx="0.08" ixy="0" ixz="0" iyy="0.075" iyz="0" izz="0.01"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://iiwa_spheres/meshes/link_3.stl"/></geometry><material name="orange"><color rgba="1 0.42 0.04 1"/></material></visual>
    <collision><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><sphere radius="0.08"/></geometry></collision>
    <collision><origin xyz="0 0.03 0.11" rpy="0 0 0"/><geometry><sphere radius="0.08"/></geometry></collision>
    <collision><origin xyz="0 0 0.2" rpy="0 0 0"/><geometry><sphere radius="0.08"/></geometry></collision>
  </link>
  <gazebo reference="iiwa_link_3"><material>Gazebo/Orange</material><mu1>0.2</mu1><mu2>0.2</mu2></gazebo>
  <link name="iiwa_link_4">
    <inertial><origin xyz="0 0.067 0.034" rpy="0 0 0"/><mass value="2.7"/><inertia ixx="0.03" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.029"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://iiwa_spheres/meshes/link_4.stl"/></geometry><material name="orange"><color rgba="1 0.42 0.04 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.08"/></geometry></collision>
    <collision><origin xyz="0 0.07 0.04" rpy="0 0 0"/><geometry><sphere radius="0.075"/></geometry></collision>
    <collision><origin xyz="0 0.14 0" rpy="0 0 0"/><geometry><sphere radius="0.07"/></geometry></collision>
  </link>
  <gazebo reference="iiwa_link_4"><material>Gazebo/Orange</material><mu1>0.2</mu1><mu2>0.2</mu2></gazebo>
  <link name="iiwa_link_5">
    <inertial><origin xyz="0.0001 0.021 0.076" rpy="0 0 0"/><mass value="1.7"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.018" iyz="0" izz="0.005"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://iiwa_spheres/meshes/link_5.stl"/></geometry><material name="orange"><color rgba="1 0.42 0.04 1"/></material></visual>
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><sphere radius="0.07"/></geometry></collision>
    <collision><origin xyz="0 0.03 0.11" rpy="0 0 0"/><geometry><sphere radius="0.065"/></geometry></collision>
    <collision><origin xyz="0 0 0.19" rpy="0 0 0"/><geometry><sphere radius="0.07"/></geometry></collision>
    <collision><origin xyz="0 0 0.2655" rpy="0 0 0"/><geometry><sphere radius="0.018"/></geometry></collision>
  </link>
  <gazebo reference="iiwa_link_5"><material>Gazebo/Orange</material><mu1>0.2</mu1><mu2>0.2</mu2></gazebo>
  <link name="iiwa_link_6">
    <inertial><origin xyz="0 0.0006 0.0004" rpy="0 0 0"/><mass value="1.8"/><inertia ixx="0.005" ixy="0" ixz="0" iyy="0.0036" iyz="0" izz="0.0047"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://iiwa_spheres/meshes/link_6.stl"/></geometry><material name="orange"><color rgba="1 0.42 0.04 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.075"/></geometry></collision>
    <collision><origin xyz="0 0.06 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <gazebo reference="iiwa_link_6"><material>Gazebo/Orange</material><mu1>0.2</mu1><mu2>0.2</mu2></gazebo>
  <link name="iiwa_link_7">
    <inertial><origin xyz="0 0 0.02" rpy="0 0 0"/><mass value="1.2"/><inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.001"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://iiwa_spheres/meshes/link_7.stl"/></geometry><material name="orange"><color rgba="1 0.42 0.04 1"/></material></visual>
    <collision><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><sphere radius="0.035"/></geometry></collision>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <gazebo reference="iiwa_link_7"><material>Gazebo/Orange</material><mu1>0.2</mu1><mu2>0.2</mu2></gazebo>
  <joint name="iiwa_joint_1" type="revolute"><parent link="iiwa_link_0"/><child link="iiwa_link_1"/><origin xyz="0 0 0.1575" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2.9670597" upper="2.9670597" effort="320" velocity="1.4835299"/><safety_controller soft_lower_limit="-2.9321531" soft_upper_limit="2.9321531" k_position="100" k_velocity="2"/><dynamics damping="0.5"/></joint>
  <transmission name="iiwa_joint_1_tran"><type>transmission_interface/SimpleTransmission</type><joint name="iiwa_joint_1"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint><actuator name="iiwa_joint_1_motor"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>
  <joint name="iiwa_joint_2" type="revolute"><parent link="iiwa_link_1"/><child link="iiwa_link_2"/><origin xyz="0 0 0.2025" rpy="1.570796327 0 3.141592654"/><axis xyz="0 0 1"/><limit lower="-2.0943951" upper="2.0943951" effort="320" velocity="1.4835299"/><safety_controller soft_lower_limit="-2.0594885" soft_upper_limit="2.0594885" k_position="100" k_velocity="2"/><dynamics damping="0.5"/></joint>
  <transmission name="iiwa_joint_2_tran"><type>transmission_interface/SimpleTransmission</type><joint name="iiwa_joint_2"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint><actuator name="iiwa_joint_2_motor"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>
  <joint name="iiwa_joint_3" type="revolute"><parent link="iiwa_link_2"/><child link="iiwa_link_3"/><origin xyz="0 0.2045 0" rpy="1.570796327 0 3.141592654"/><axis xyz="0 0 1"/><limit lower="-2.9670597" upper="2.9670597" effort="176" velocity="1.7453293"/><safety_controller soft_lower_limit="-2.9321531" soft_upper_limit="2.9321531" k_position="100" k_velocity="2"/><dynamics damping="0.5"/></joint>
  <transmission name="iiwa_joint_3_tran"><type>transmission_interface/SimpleTransmission</type><joint name="iiwa_joint_3"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint><actuator name="iiwa_joint_3_motor"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>
  <joint name="iiwa_joint_4" type="revolute"><parent link="iiwa_link_3"/><child link="iiwa_link_4"/><origin xyz="0 0 0.2155" rpy="1.570796327 0 0"/><axis xyz="0 0 1"/><limit lower="-2.0943951" upper="2.0943951" effort="176" velocity="1.3089969"/><safety_controller soft_lower_limit="-2.0594885" soft_upper_limit="2.0594885" k_position="100" k_velocity="2"/><dynamics damping="0.5"/></joint>
  <transmission name="iiwa_joint_4_tran"><type>transmission_interface/SimpleTransmission</type><joint name="iiwa_joint_4"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint><actuator name="iiwa_joint_4_motor"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>
  <joint name="iiwa_joint_5" type="revolute"><parent link="iiwa_link_4"/><child link="iiwa_link_5"/><origin xyz="0 0.1845 0" rpy="-1.570796327 3.141592654 0"/><axis xyz="0 0 1"/><limit lower="-2.9670597" upper="2.9670597" effort="110" velocity="2.2689280"/><safety_controller soft_lower_limit="-2.9321531" soft_upper_limit="2.9321531" k_position="100" k_velocity="2"/><dynamics damping="0.5"/></joint>
  <transmission name="iiwa_joint_5_tran"><type>transmission_interface/SimpleTransmission</type><joint name="iiwa_joint_5"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint><actuator name="iiwa_joint_5_motor"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>
  <joint name="iiwa_joint_6" type="revolute"><parent link="iiwa_link_5"/><child link="iiwa_link_6"/><origin xyz="0 0 0.2155" rpy="1.570796327 0 0"/><axis xyz="0 0 1"/><limit lower="-2.0943951" upper="2.0943951" effort="40" velocity="2.3561945"/><safety_controller soft_lower_limit="-2.0594885" soft_upper_limit="2.0594885" k_position="100" k_velocity="2"/><dynamics damping="0.5"/></joint>
  <transmission name="iiwa_joint_6_tran"><type>transmission_interface/SimpleTransmission</type><joint name="iiwa_joint_6"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint><actuator name="iiwa_joint_6_motor"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>
  <joint name="iiwa_joint_7" type="revolute"><parent link="iiwa_link_6"/><child link="iiwa_link_7"/><origin xyz="0 0.081 0" rpy="-1.570796327 3.141592654 0"/><axis xyz="0 0 1"/><limit lower="-3.0543262" upper="3.0543262" effort="40" velocity="2.3561945"/><safety_controller soft_lower_limit="-3.0194196" soft_upper_limit="3.0194196" k_position="100" k_velocity="2"/><dynamics damping="0.5"/></joint>
  <transmission name="iiwa_joint_7_tran"><type>transmission_interface/SimpleTransmission</type><joint name="iiwa_joint_7"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint><actuator name="iiwa_joint_7_motor"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>
  <joint name="iiwa_joint_ee" type="fixed"><parent link="iiwa_link_7"/><child link="iiwa_link_ee"/><origin xyz="0 0 0.045" rpy="0 0 0"/></joint>
  <link name="iiwa_link_ee"/>
  <gazebo><plugin name="gazebo_ros_control" filename="libgazebo_ros_control.so"><robotNamespace>/iiwa</robotNamespace></plugin><self_collide>true</self_collide><disable_collision link1="iiwa_link_5" link2="iiwa_link_7"/></gazebo>
</robot>
