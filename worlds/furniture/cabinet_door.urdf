<?xml version="1.0"?>
<!-- A base cabinet with a right-hinged door, in the PartNet-Mobility style: a fixed base link (the
     carcass), one revolute joint, one moving link (the door; its handle bar is the handle shape
     of the side file, its mass is in the door's inertial), primitive
     collisions, an <inertial> on the moving link. URDF has no spring, and Bullet ignores URDF
     damping and friction: those, the handle point and the task are in cabinet_door.yaml.
     Frame F (cabinet): origin at the centre of the closed door panel,
     x out of the front (towards whoever opens it), z up; seen from the front, +y is on the right.
     The door is closed at joint position 0 and opens for positive angles. -->
<robot name="cabinet_door">
  <link name="carcass">
    <!-- Behind the door, 5 mm clear of the closed panel's back face (x = -0.01). -->
    <collision>
      <origin xyz="-0.215 0 0" rpy="0 0 0"/>
      <geometry><box size="0.40 0.50 0.60"/></geometry>
    </collision>
  </link>
  <!-- Hinge on the right edge of the door's front face. -->
  <joint name="hinge" type="revolute">
    <parent link="carcass"/>
    <child link="door"/>
    <origin xyz="0.01 0.25 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2.0944" effort="0" velocity="0"/>
  </joint>
  <link name="door">
    <!-- A 3 kg panel (0.02 x 0.50 x 0.60 m) and a 0.3 kg handle bar (radius 12 mm, 0.15 m long,
         6 cm proud of the panel, 0.45 m from the hinge), combined: the centre of mass is off the
         panel's centre and the inertia about it has a product term ixy (not diagonal in the
         link frame). -->
    <inertial>
      <origin xyz="-0.003636 -0.268182 0" rpy="0 0 0"/>
      <mass value="3.3"/>
      <inertia ixx="0.16398239" ixy="0.00381818" ixz="0" iyy="0.09200966" iyz="0" izz="0.07486705"/>
    </inertial>
    <collision>
      <origin xyz="-0.01 -0.25 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.50 0.60"/></geometry>
    </collision>
  </link>
</robot>
