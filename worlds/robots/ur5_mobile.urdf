<?xml version="1.0"?>
<!-- A UR5-class 6-DoF arm on an omnidirectional platform: the mobile manipulator of the paper's
     Sec. 2.3 and 3.1, for ajar.

     Where the numbers come from
     - Kinematics: the UR5's public DH parameters (d1 0.089159, a2 -0.425, a3 -0.39225, d4 0.10915,
       d5 0.09465, d6 0.0823 m), laid out as the classic ur_description ur5 URDF does (equivalent
       to the DH model: the same joint angles give the same arm shape), with the shoulder offset
       0.13585, the elbow offset -0.1197 and the wrist-1 offset 0.093 m along the joint axes
       (0.13585 - 0.1197 + 0.093 = d4).
     - Masses: UR's published link masses as in ur_description (base 4.0, shoulder 3.7, upper arm
       8.393, forearm 2.275, wrists 1.219, 1.219, 0.1879 kg); effort limits 150 N m for the three
       large joints and 28 N m for the wrists, 3.15 rad/s everywhere (the UR5 datasheet's 180 deg/s).
     - Inertias are stand-ins, not UR data: every link is a solid cylinder of its collision
       cylinder's size with its centre of mass at the cylinder's centre; the platform a solid box.
     - Every <inertial> has rpy="0 0 0" and a diagonal inertia, and where fixed links merge into
       their moving parent (wrist_3_link carries ft_sensor, hand and grasp_point) their centres of
       mass all lie on one axis of the link frame (the flange axis, y of wrist_3_link), so the merged
       inertia stays diagonal: ajar's Bullet scene puts each link frame at its centre of mass with
       the link's axes (sim/src/bullet_world.cpp rejects anything else).
     - Collision shapes are cylinders around each link's axis (radius 0.06 m shoulder and upper arm,
       0.05 m forearm, 0.045 m wrists, 0.04 m hand): the UR5's housings are 0.09-0.12 m across.
       Joint damping and friction are not modelled (Bullet ignores them).

     Frames
     - mobile_base (P): on the floor at the footprint centre, x forward, z up. The platform is a
       0.60 x 0.50 x 0.36 m box from z = 0.02 (ground clearance of the wheels) to z = 0.38.
     - base_link (A): the arm's mounting flange on top of the platform, 0.15 m forward of centre.
     - ft_sensor: the wrist force/torque sensor frame at the flange, z along the flange axis (as
       ur_description's tool0). hand: the gripper, frame at the flange. grasp_point (E): the tool
       centre point, 0.14 m out along the flange axis.
     - Zero configuration (the DH one): upper arm and forearm horizontal along +x of base_link,
       the wrist hanging below, the flange pointing along +y. As in ur_description, base_link is
       the UR controller's base frame turned 180 deg about z.

     Joint limits: the hardware allows +-360 deg on every joint; these are conservative software
     limits (paper Sec. 2.3: "setting conservative limits to prevent singularities (e.g. elbow
     singularity)"), so that eq. (9)'s joint-limit quality also keeps the arm off its singularities.
     - shoulder_pan [-180, 180] deg: one turn, no cable wind-up.
     - shoulder_lift [-180, 0] deg: the upper arm stays at or above horizontal (0 is forward
       horizontal, -90 straight up, -180 backward horizontal): it never swings down at the platform.
     - elbow [15, 165] deg: one branch, "elbow up" when reaching forward, away from the stretched
       (0) and the folded (180) elbow singularity.
     - wrist_1 [-135, 135] deg: a 270 deg range, centred near the ready posture's 9 deg.
     - wrist_2 [15, 165] deg: wrist_2 = 0 or 180 aligns the wrist_1 and wrist_3 axes (the wrist
       singularity); this branch has the wrist_2 axis pointing down in the ready posture.
     - wrist_3 [-270, 270] deg: a flange with no cable to wind up, 1.5 turns each way.
     The shoulder singularity (the wrist centre on the pan axis) cannot be excluded by joint limits;
     the ready posture keeps the wrist centre 0.3 m from it.

     Ready posture (every joint at least 54 deg inside its limits):
       q = (-21, -104, 95, 9, 69, 0) deg
         (shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3)
     With mobile_base at the origin, forward kinematics of this file's chain (base_link to
     grasp_point, base at X_PA = (0.15, 0, 0.38)) put the grasp point at
     p_PE = (0.67712, -0.00009, 0.84825) m, its flange axis exactly along +x
     (wrist_1 = -(lift + elbow) keeps the wrist_2 axis vertical, wrist_2 = 90 deg + pan turns the
     flange forward), the elbow above the platform at z = 0.88 m and the wrist centre 0.30 m from
     the pan axis;
     tests/geometry/urdf_loader_test.cpp checks these figures. -->
<robot name="ur5_mobile">

  <!-- The platform: 60 kg, a solid 0.60 x 0.50 x 0.36 m box centred 0.20 m above the floor.
       I_xx = m (y^2 + z^2) / 12 = 1.898, I_yy = m (x^2 + z^2) / 12 = 2.448,
       I_zz = m (x^2 + y^2) / 12 = 3.05 kg m^2. -->
  <link name="mobile_base">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <mass value="60"/>
      <inertia ixx="1.898" ixy="0" ixz="0" iyy="2.448" iyz="0" izz="3.05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><box size="0.6 0.5 0.36"/></geometry>
    </collision>
  </link>

  <!-- The arm stands on the platform's top face (z = 0.38), 0.15 m forward of centre. -->
  <joint name="arm_mount" type="fixed">
    <parent link="mobile_base"/>
    <child link="base_link"/>
    <origin xyz="0.15 0 0.38" rpy="0 0 0"/>
  </joint>

  <!-- The arm's base: a cylinder of radius 0.075 m up to 0.086 m, just below the shoulder. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.043" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.00809033" ixy="0" ixz="0" iyy="0.00809033" iyz="0" izz="0.01125"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.043" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.086"/></geometry>
    </collision>
  </link>

  <!-- d1 = 0.089159 m up to the shoulder. -->
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- -180 .. 180 deg -->
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="150" velocity="3.15"/>
  </joint>

  <!-- The shoulder: a vertical cylinder of radius 0.06 m, 0.15 m long, about the pan axis. -->
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3.7"/>
      <inertia ixx="0.0102675" ixy="0" ixz="0" iyy="0.0102675" iyz="0" izz="0.00666"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.15"/></geometry>
    </collision>
  </link>

  <!-- The lift axis is the shoulder's y axis, 0.13585 m out; the upper arm's frame has z along
       the upper arm (rpy turns it to point along the shoulder's x at zero). -->
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0.13585 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <!-- -180 .. 0 deg -->
    <limit lower="-3.141592653589793" upper="0" effort="150" velocity="3.15"/>
  </joint>

  <!-- |a2| = 0.425 m: a cylinder of radius 0.06 m from the lift axis to the elbow. -->
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="0 0 0.2125" rpy="0 0 0"/>
      <mass value="8.393"/>
      <inertia ixx="0.133886" ixy="0" ixz="0" iyy="0.133886" iyz="0" izz="0.0151074"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.2125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.425"/></geometry>
    </collision>
  </link>

  <!-- The elbow at the end of the upper arm, offset -0.1197 m back along the joint axes. -->
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 -0.1197 0.425" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- 15 .. 165 deg -->
    <limit lower="0.2617993877991494" upper="2.8797932657906435" effort="150" velocity="3.15"/>
  </joint>

  <!-- |a3| = 0.39225 m: a cylinder of radius 0.05 m from the elbow to wrist 1. -->
  <link name="forearm_link">
    <inertial>
      <origin xyz="0 0 0.196125" rpy="0 0 0"/>
      <mass value="2.275"/>
      <inertia ixx="0.0305912" ixy="0" ixz="0" iyy="0.0305912" iyz="0" izz="0.00284375"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.196125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.39225"/></geometry>
    </collision>
  </link>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="0 0 0.39225" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <!-- -135 .. 135 deg -->
    <limit lower="-2.356194490192345" upper="2.356194490192345" effort="28" velocity="3.15"/>
  </joint>

  <!-- Wrist 1: a cylinder of radius 0.045 m, 0.12 m long, along the wrist-1 axis (y) over the
       0.093 m to the wrist-2 axis. -->
  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 0.0465 0" rpy="0 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.00207992" ixy="0" ixz="0" iyy="0.00123424" iyz="0" izz="0.00207992"/>
    </inertial>
    <collision>
      <origin xyz="0 0.0465 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.12"/></geometry>
    </collision>
  </link>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0.093 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- 15 .. 165 deg -->
    <limit lower="0.2617993877991494" upper="2.8797932657906435" effort="28" velocity="3.15"/>
  </joint>

  <!-- Wrist 2: a cylinder of radius 0.045 m, 0.12 m long, along the wrist-2 axis (z) over
       d5 = 0.09465 m to the wrist-3 axis. -->
  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0 0.047325" rpy="0 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.00207992" ixy="0" ixz="0" iyy="0.00207992" iyz="0" izz="0.00123424"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.047325" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.12"/></geometry>
    </collision>
  </link>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- -270 .. 270 deg -->
    <limit lower="-4.71238898038469" upper="4.71238898038469" effort="28" velocity="3.15"/>
  </joint>

  <!-- Wrist 3: a cylinder of radius 0.045 m along the flange axis (y) over d6 = 0.0823 m. -->
  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0.04115 0" rpy="0 0 0"/>
      <mass value="0.1879"/>
      <inertia ixx="0.000201183" ixy="0" ixz="0" iyy="0.000190249" iyz="0" izz="0.000201183"/>
    </inertial>
    <collision>
      <origin xyz="0 0.04115 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.0823"/></geometry>
    </collision>
  </link>

  <!-- The wrist F/T sensor frame at the flange: rpy turns z onto the flange axis (wrist_3's y). -->
  <joint name="ft_sensor_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="ft_sensor"/>
    <origin xyz="0 0.0823 0" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="ft_sensor"/>

  <!-- The gripper beyond the sensor: everything the sensor carries. 0.9 kg, a solid cylinder of
       radius 0.04 m and 0.12 m along the flange axis, its centre of mass 0.06 m out. -->
  <joint name="hand_joint" type="fixed">
    <parent link="ft_sensor"/>
    <child link="hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.00144" ixy="0" ixz="0" iyy="0.00144" iyz="0" izz="0.00072"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.12"/></geometry>
    </collision>
  </link>

  <!-- The tool centre point, 0.14 m out along the flange axis, between the fingers. -->
  <joint name="grasp_point_joint" type="fixed">
    <parent link="hand"/>
    <child link="grasp_point"/>
    <origin xyz="0 0 0.14" rpy="0 0 0"/>
  </joint>
  <link name="grasp_point"/>
</robot>
