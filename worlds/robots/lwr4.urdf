<?xml version="1.0"?>
<!-- A KUKA LWR 4-like 7-DoF arm for ajar. Kinematics follow the public LWR 4 dimensions
     (0.3105 m base to J2, 0.4 m J2 to J4, 0.39 m J4 to J6, 0.078 m J6 to flange); limits are the
     datasheet ones (+-170 deg for J1, J3, J5, J7; +-120 deg for J2, J4, J6; 176/176/100/100/100/38/38 N m).
     Masses (~14.4 kg arm, a 0.9 kg hand, a 3.5 kg base) and inertias are plausible stand-ins, not
     KUKA data: each link is modelled as a solid cylinder. Every <inertial> has rpy="0 0 0" and a
     diagonal inertia in link axes, because ajar's Bullet scene puts each link's frame at its centre
     of mass with the link's axes (sim/src/bullet_world.cpp rejects anything else).
     Joint damping and friction are not modelled (Bullet ignores them): the controller's impedance
     law is the arm's only damping.
     Zero configuration: the arm points straight up along the base z axis.
     Link frame i sits on joint i's axis; the grasp point lwr_ee is 0.05 m beyond the flange. -->
<robot name="lwr4">
  <!-- Fixed base: J1 sits 0.11 m above the mounting plate. -->
  <link name="lwr_base">
    <inertial>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.00781667" ixy="0" ixz="0" iyy="0.00781667" iyz="0" izz="0.008575"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.11"/></geometry>
    </collision>
  </link>
  <joint name="lwr_j1" type="revolute">
    <parent link="lwr_base"/>
    <child link="lwr_link1"/>
    <origin xyz="0 0 0.11" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597" upper="2.9670597" effort="176" velocity="1.9"/>
  </joint>
  <link name="lwr_link1">
    <inertial>
      <origin xyz="0 0 0.11025" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.0118969" ixy="0" ixz="0" iyy="0.0118969" iyz="0" izz="0.00570375"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.10025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.2005"/></geometry>
    </collision>
  </link>
  <joint name="lwr_j2" type="revolute">
    <parent link="lwr_link1"/>
    <child link="lwr_link2"/>
    <origin xyz="0 0 0.2005" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="176" velocity="1.9"/>
  </joint>
  <link name="lwr_link2">
    <inertial>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.0118519" ixy="0" ixz="0" iyy="0.0118519" iyz="0" izz="0.00570375"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="lwr_j3" type="revolute">
    <parent link="lwr_link2"/>
    <child link="lwr_link3"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597" upper="2.9670597" effort="100" velocity="1.9"/>
  </joint>
  <link name="lwr_link3">
    <inertial>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.0118519" ixy="0" ixz="0" iyy="0.0118519" iyz="0" izz="0.00570375"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="lwr_j4" type="revolute">
    <parent link="lwr_link3"/>
    <child link="lwr_link4"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="100" velocity="1.9"/>
  </joint>
  <link name="lwr_link4">
    <inertial>
      <origin xyz="0 0 0.105" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.0109744" ixy="0" ixz="0" iyy="0.0109744" iyz="0" izz="0.00570375"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.19"/></geometry>
    </collision>
  </link>
  <joint name="lwr_j5" type="revolute">
    <parent link="lwr_link4"/>
    <child link="lwr_link5"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597" upper="2.9670597" effort="100" velocity="2.2"/>
  </joint>
  <!-- Collision cylinder stops 0.075 m short of J6: link 7 stays within 0.088 m of the J6/J7 intersection, so links 5 and 7 never touch at any J6 angle. -->
  <link name="lwr_link5">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.00719667" ixy="0" ixz="0" iyy="0.00719667" iyz="0" izz="0.00306"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0625" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.125"/></geometry>
    </collision>
  </link>
  <joint name="lwr_j6" type="revolute">
    <parent link="lwr_link5"/>
    <child link="lwr_link6"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="38" velocity="2.2"/>
  </joint>
  <!-- Wrist: J6 and J7 intersect at this frame origin, so link 6 is a compact body around it. -->
  <link name="lwr_link6">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00336" ixy="0" ixz="0" iyy="0.00336" iyz="0" izz="0.00288"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
  </link>
  <joint name="lwr_j7" type="revolute">
    <parent link="lwr_link6"/>
    <child link="lwr_link7"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597" upper="2.9670597" effort="38" velocity="2.2"/>
  </joint>
  <!-- Flange link: 0.078 m from the J6/J7 intersection to the tool flange. -->
  <link name="lwr_link7">
    <inertial>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.00022675" ixy="0" ixz="0" iyy="0.00022675" iyz="0" izz="0.0002"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.078"/></geometry>
    </collision>
  </link>
  <!-- Hand: a 0.9 kg gripper body between the flange and the grasp point, whose frame lwr_ee is the
       grasp point 0.05 m beyond the flange (0.128 m from the J6/J7 intersection). Its inertia about
       the J7 axis (~1.1e-3 kg m^2) is what lets J7 take a 500 N m/rad stiffness at 1 kHz: with the
       bare flange alone (2e-4 kg m^2) the explicit spring-damper of J7 is unstable at that rate. -->
  <joint name="lwr_ee_joint" type="fixed">
    <parent link="lwr_link7"/>
    <child link="lwr_ee"/>
    <origin xyz="0 0 0.128" rpy="0 0 0"/>
  </joint>
  <link name="lwr_ee">
    <inertial>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.00075" ixy="0" ixz="0" iyy="0.00075" iyz="0" izz="0.001125"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.05"/></geometry>
    </collision>
  </link>
</robot>
