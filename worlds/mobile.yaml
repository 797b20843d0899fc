# The paper's first robot (Sec. 2.3, 3.1): an admittance-controlled UR5-class arm with a wrist
# force/torque sensor on an omnidirectional base, before a wide cupboard door, a deep bottom drawer
# and a microwave (the three kinds Sec. 3.1 names). With the base held still the arm alone cannot open the door (its elbow reaches its limit
# at about 65 deg) and pulls the drawer only by folding into the critical zone around the base.
# Field reference: worlds/README.md.
gravity_m_per_s2: [0, 0, -9.81]
time_step_s: 0.001
params: params/default.yaml

robot:
  model: ur5_mobile
  base_pose: {xyz_m: [-0.10, -0.35, 0], rpy_deg: [0, 0, 0]}   # the platform frame, on the floor
  seed_posture_deg: [-21, -104, 95, 9, 69, 0]   # the URDF's ready posture
  home_deg: [0, -130, 130, -90, 90, 0]          # the start from home: the arm tucked above the platform's front, out of the critical zone
  mobile_base:
    max_speed_m_per_s: 0.3
    max_yaw_rate_deg_per_s: 30
    max_accel_m_per_s2: 0.5
    max_yaw_accel_deg_per_s2: 60
    max_force_N: 2000         # the drives' bound (the platform weighs 60 kg)
    max_torque_Nm: 500
  servo:                      # the arm's stiff joint servo under the velocity commands
    bandwidth_hz: 15          # every joint's tracking error decays at this rate (computed torque)
    damping_ratio: 1.0
    max_tracking_error_deg: 3

furniture:
  - name: cupboard_carcass            # behind the door, 5 mm clear of the closed panel
    size_m: [0.40, 0.92, 0.72]
    pose: {xyz_m: [0.985, 0.40, 0.85], rpy_deg: [0, 0, 0]}
  - name: microwave_carcass           # on the counter left of the cupboard, 5 mm behind its door
    size_m: [0.35, 0.45, 0.30]
    pose: {xyz_m: [0.955, 1.525, 0.95], rpy_deg: [0, 0, 0]}
  - name: counter                     # under the microwave
    size_m: [0.50, 0.60, 0.80]
    pose: {xyz_m: [1.00, 1.525, 0.40], rpy_deg: [0, 0, 0]}
  - name: drawer_cabinet              # under the drawer, to the robot's right
    size_m: [0.50, 0.50, 0.25]
    pose: {xyz_m: [1.035, -0.75, 0.25], rpy_deg: [0, 0, 0]}

mechanisms:
  - name: cupboard_door               # 0.9 m wide, hinged on the left, opened to 90 deg
    type: revolute
    axis_point_m: [0.76, 0.85, 0.85]  # on the panel's front face, at its left edge
    axis: [0, 0, -1]                  # positive rotation swings the free edge towards the robot
    handle:
      point_m: [0.70, 0.00, 0.85]     # a vertical bar 6 cm proud, 5 cm from the free edge
      shape: {radius_m: 0.012, length_m: 0.15, pose: {xyz_m: [0.70, 0.00, 0.85], rpy_deg: [0, 0, 0]}}
    body: {size_m: [0.02, 0.90, 0.70], pose: {xyz_m: [0.77, 0.40, 0.85], rpy_deg: [0, 0, 0]}}
    mass_kg: 5.0
    damping_Nms_per_rad: 0.3
    friction_Nm: 0.5
    spring_Nm_per_rad: 0
    preload_Nm: 0
    lower_deg: 0
    upper_deg: 120
    task: {target_deg: 90, time_limit_s: 40, initial_direction: [-1, 0, 0]}

  - name: drawer                      # a bottom drawer pulled 0.45 m towards the robot: with the base
                                      # held, the arm would fold into the critical zone
    type: prismatic
    axis: [-1, 0, 0]
    handle:
      point_m: [0.72, -0.75, 0.45]
      shape: {radius_m: 0.012, length_m: 0.20, pose: {xyz_m: [0.72, -0.75, 0.45], rpy_deg: [90, 0, 0]}}
    body: {size_m: [0.50, 0.40, 0.15], pose: {xyz_m: [1.03, -0.75, 0.45], rpy_deg: [0, 0, 0]}}
    mass_kg: 4.0
    damping_Ns_per_m: 5.0
    friction_N: 3.0
    spring_N_per_m: 0
    preload_N: 0
    lower_m: 0
    upper_m: 0.50
    task: {target_m: 0.45, time_limit_s: 30, initial_direction: [-1, 0, 0]}

  - name: microwave                   # hinged on the left, 0.30 m to the handle, the robot beside it
    type: revolute
    axis_point_m: [0.76, 1.75, 0.95]
    axis: [0, 0, -1]
    handle:
      point_m: [0.70, 1.46, 0.95]
      shape: {radius_m: 0.010, length_m: 0.12, pose: {xyz_m: [0.70, 1.46, 0.95], rpy_deg: [0, 0, 0]}}
    body: {size_m: [0.02, 0.45, 0.30], pose: {xyz_m: [0.77, 1.525, 0.95], rpy_deg: [0, 0, 0]}}
    mass_kg: 1.5
    damping_Nms_per_rad: 0.1
    friction_Nm: 0.2
    spring_Nm_per_rad: 0
    preload_Nm: 0
    lower_deg: 0
    upper_deg: 110
    task:
      target_deg: 80
      time_limit_s: 20
      initial_direction: [-1, 0, 0]
      robot_base_pose: {xyz_m: [-0.10, 1.10, 0], rpy_deg: [0, 0, 0]}
