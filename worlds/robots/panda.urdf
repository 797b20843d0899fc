<?xml version="1.0"?>
<!-- Written by scripts/make_panda_meshes.py (run it again instead of editing this file).
     A Franka Emika Panda-class 7-DoF torque-controlled arm for ajar, from the Panda's published
     kinematic parameters: the Craig (modified) DH table
       a     = [0, 0, 0, 0.0825, -0.0825, 0, 0.088, 0] m
       d     = [0.333, 0, 0.316, 0, 0.384, 0, 0, 0.107] m
       alpha = [0, -pi/2, pi/2, pi/2, -pi/2, pi/2, pi/2, 0]
     (the offsets of 0.0825 m at the elbow and 0.088 m at the wrist set it apart from the LWR):
     each joint's origin xyz = (a, -sin(alpha) d, cos(alpha) d), rpy = (alpha, 0, 0).
     Limits: Franka's datasheet (positions; 2.175 / 2.61 rad/s; 87 / 12 N m).
     Masses: the identified values of Gaz et al. (IEEE RA-L 2019), rounded to 10 g. Centres of mass
     and inertias are estimates, not Franka data: each link's convex hull filled uniformly with its
     mass, the off-diagonal products dropped (every <inertial> has rpy="0 0 0" and a diagonal
     inertia in link axes, as ajar's Bullet scene takes them).
     Collision geometry: one convex hull per link (panda_meshes/*.obj, in each link's frame).
     Joint damping and friction are not modelled (Bullet ignores them).
     Zero configuration: the arm straight up, the flange pointing down at x = 0.088 m.
     The hand is part of this file: a 0.73 kg body with two fixed fingers on a 45 deg angled adapter
     (panda_hand: the flange frame panda_link8 pitched 45 deg about its y axis, 2 cm out); the grasp
     point panda_grasp lies between the fingertips, 0.1034 m along the hand's axis (Franka's TCP).
     The adapter is ajar's choice, not Franka's: with J6 in [-1, 215] deg an axial hand cannot point
     horizontally at the kitchen's low, near handles (scripts/make_panda_meshes.py says why). -->
<robot name="panda">
  <link name="panda_link0">
    <inertial>
      <origin xyz="-0.00960829 5.12278e-20 0.0672581" rpy="0 0 0"/>
      <mass value="2.92"/>
      <inertia ixx="0.00992182" ixy="0" ixz="0" iyy="0.0100188" iyz="0" izz="0.0104371"/>
    </inertial>
    <collision>
      <geometry><mesh filename="panda_meshes/link0.obj"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link1">
    <inertial>
      <origin xyz="8.47752e-13 3.39893e-12 -0.0707719" rpy="0 0 0"/>
      <mass value="4.97"/>
      <inertia ixx="0.0277476" ixy="0" ixz="0" iyy="0.0277476" iyz="0" izz="0.0102452"/>
    </inertial>
    <collision>
      <geometry><mesh filename="panda_meshes/link1.obj"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.570796326794897 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link2">
    <inertial>
      <origin xyz="-9.08101e-12 -0.0620363 2.43325e-12" rpy="0 0 0"/>
      <mass value="0.65"/>
      <inertia ixx="0.00334217" ixy="0" ixz="0" iyy="0.0012053" iyz="0" izz="0.00334217"/>
    </inertial>
    <collision>
      <geometry><mesh filename="panda_meshes/link2.obj"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 1.93494e-17" rpy="1.570796326794897 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0.025762 -3.2847e-12 -0.0501542" rpy="0 0 0"/>
      <mass value="3.23"/>
      <inertia ixx="0.0142004" ixy="0" ixz="0" iyy="0.0180034" iyz="0" izz="0.00931497"/>
    </inertial>
    <collision>
      <geometry><mesh filename="panda_meshes/link3.obj"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.570796326794897 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link4">
    <inertial>
      <origin xyz="-0.0309196 0.0583914 9.13393e-13" rpy="0 0 0"/>
      <mass value="3.59"/>
      <inertia ixx="0.0118682" ixy="0" ixz="0" iyy="0.00963265" iyz="0" izz="0.016218"/>
    </inertial>
    <collision>
      <geometry><mesh filename="panda_meshes/link4.obj"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 2.35132e-17" rpy="-1.570796326794897 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link5">
    <inertial>
      <origin xyz="1.70098e-18 0.00234118 -0.116309" rpy="0 0 0"/>
      <mass value="1.23"/>
      <inertia ixx="0.0102164" ixy="0" ixz="0" iyy="0.010098" iyz="0" izz="0.00178379"/>
    </inertial>
    <collision>
      <geometry><mesh filename="panda_meshes/link5.obj"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.570796326794897 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link6">
    <inertial>
      <origin xyz="0.0419819 -2.65431e-12 -6.78385e-13" rpy="0 0 0"/>
      <mass value="1.67"/>
      <inertia ixx="0.00188775" ixy="0" ixz="0" iyy="0.00437113" iyz="0" izz="0.00438612"/>
    </inertial>
    <collision>
      <geometry><mesh filename="panda_meshes/link6.obj"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.570796326794897 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link7">
    <inertial>
      <origin xyz="1.03894e-12 -1.77997e-12 0.0417295" rpy="0 0 0"/>
      <mass value="0.74"/>
      <inertia ixx="0.00127787" ixy="0" ixz="0" iyy="0.00127787" iyz="0" izz="0.000686045"/>
    </inertial>
    <collision>
      <geometry><mesh filename="panda_meshes/link7.obj"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="panda_link8"/>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="-0.0229809703886 0 0.02" rpy="0 0.7853981633974483 0"/>
  </joint>
  <link name="panda_hand">
    <inertial>
      <origin xyz="0 0 0.0325" rpy="0 0 0"/>
      <mass value="0.73"/>
      <inertia ixx="0.00179534" ixy="0" ixz="0" iyy="0.000476021" iyz="0" izz="0.00179534"/>
    </inertial>
    <collision>
      <geometry><mesh filename="panda_meshes/hand.obj"/></geometry>
    </collision>
    <collision>
      <geometry><mesh filename="panda_meshes/finger_left.obj"/></geometry>
    </collision>
    <collision>
      <geometry><mesh filename="panda_meshes/finger_right.obj"/></geometry>
    </collision>
  </link>
  <joint name="panda_grasp_joint" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_grasp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
  <link name="panda_grasp"/>
</robot>
