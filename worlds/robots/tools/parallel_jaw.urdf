<?xml version="1.0"?>
<!-- ajar's simple parallel-jaw hand, 0.80 kg, for any arm (robot.tool: parallel_jaw, worlds/README.md).
     Frames: parallel_jaw_base (T) sits on the arm's flange face, z along the tool axis, x across the
     palm's long side; parallel_jaw_tcp (the grasp point E) lies between the fingertips, 0.095 m out,
     with T's axes. The jaws stand open 40 mm: ajar holds a handle by a point constraint, so the
     fingers are fixed here (a hand description whose finger joints move is held at their zero).
     Sizes and masses are of the 2-finger grippers of this class (a 0.09 x 0.05 x 0.06 m palm of
     0.70 kg, 50 g fingers 50 mm long), inertias of uniform boxes. -->
<robot name="parallel_jaw">
  <link name="parallel_jaw_base">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.70"/>
      <!-- m/12 (b^2 + c^2) for the 0.09 x 0.05 x 0.06 m palm -->
      <inertia ixx="0.000355833" ixy="0" ixz="0" iyy="0.0006825" iyz="0" izz="0.000618333"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.09 0.05 0.06"/></geometry>
    </collision>
  </link>
  <joint name="parallel_jaw_left_finger_joint" type="fixed">
    <parent link="parallel_jaw_base"/>
    <child link="parallel_jaw_left_finger"/>
    <origin xyz="0.03 0 0.085" rpy="0 0 0"/>
  </joint>
  <link name="parallel_jaw_left_finger">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <!-- m/12 (b^2 + c^2) for a 0.02 x 0.02 x 0.05 m finger -->
      <inertia ixx="0.0000120833" ixy="0" ixz="0" iyy="0.0000120833" iyz="0" izz="0.00000333333"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.05"/></geometry>
    </collision>
  </link>
  <joint name="parallel_jaw_right_finger_joint" type="fixed">
    <parent link="parallel_jaw_base"/>
    <child link="parallel_jaw_right_finger"/>
    <origin xyz="-0.03 0 0.085" rpy="0 0 0"/>
  </joint>
  <link name="parallel_jaw_right_finger">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.0000120833" ixy="0" ixz="0" iyy="0.0000120833" iyz="0" izz="0.00000333333"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.05"/></geometry>
    </collision>
  </link>
  <joint name="parallel_jaw_tcp_joint" type="fixed">
    <parent link="parallel_jaw_base"/>
    <child link="parallel_jaw_tcp"/>
    <origin xyz="0 0 0.095" rpy="0 0 0"/>
  </joint>
  <link name="parallel_jaw_tcp"/>
</robot>
