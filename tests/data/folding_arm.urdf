<?xml version="1.0"?>
<!-- A planar two-joint arm that folds onto itself (the self-collision tests): a sphere of 0.05 m
     on the base at the origin, a bare link 1 of 0.2 m, and on link 2 a sphere of 0.05 m 0.2 m
     beyond joint 2. Folding joint 2 by q brings the two spheres 0.4 |cos(q / 2)| apart: they
     touch at |q| = 2 acos(0.25) = 2.636 rad. -->
<robot name="folding_arm">
  <link name="l0">
    <inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute"><parent link="l0"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="5"/></joint>
  <link name="l1">
    <inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.2 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="5"/></joint>
  <link name="l2">
    <inertial><origin xyz="0.2 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0.2 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="tip" type="fixed"><parent link="l2"/><child link="ee"/><origin xyz="0.2 0 0"/></joint>
  <link name="ee"/>
</robot>
