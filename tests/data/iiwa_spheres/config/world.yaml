# The default world's three mechanisms with the test robot (tests/data/iiwa_spheres).
gravity_m_per_s2: [0, 0, -9.81]
time_step_s: 0.001
params: ../../../../worlds/params/default.yaml

robot:
  urdf: ../urdf/iiwa_spheres.urdf
  base_link: iiwa_link_0
  ee_link: iiwa_link_ee
  actuation: torque
  srdf: iiwa_spheres.srdf     # MoveIt's: filters the wrist pair (links 5 and 7) that overlaps at rest
  base_pose: {xyz_m: [0, 0, 0], rpy_deg: [0, 0, 0]}
  seed_posture_deg: [0, 40, 0, -70, 0, 40, 0]
  home_deg: [0, -30, 0, -90, 0, 30, 0]
furniture:
  - name: cupboard_carcass          # behind the door, 5 mm clear of the closed panel
    size_m: [0.40, 0.50, 0.60]
    pose: {xyz_m: [1.035, 0.20, 0.55], rpy_deg: [0, 0, 0]}

mechanisms:
  - name: cupboard_door             # vertical hinge on the left (seen from the robot), handle 0.45 m out, 6 cm proud
    type: revolute
    axis_point_m: [0.81, 0.45, 0.55]   # on the panel's front face
    axis: [0, 0, -1]                # positive rotation swings the free edge towards the robot
    handle: {point_m: [0.75, 0.0, 0.55]}
    body: {size_m: [0.02, 0.50, 0.60], pose: {xyz_m: [0.82, 0.20, 0.55], rpy_deg: [0, 0, 0]}}
    mass_kg: 3.0
    damping_Nms_per_rad: 0.2
    friction_Nm: 0.3
    spring_Nm_per_rad: 0
    preload_Nm: 0
    lower_deg: 0
    upper_deg: 120
    task: {target_deg: 80, time_limit_s: 20, initial_direction: [-1, 0, 0]}

  - name: drawer                    # horizontal, pulled along -y, beside the robot
    type: prismatic
    axis: [0, -1, 0]
    handle: {point_m: [0.25, 0.80, 0.45]}
    body: {size_m: [0.40, 0.40, 0.15], pose: {xyz_m: [0.25, 1.06, 0.45], rpy_deg: [0, 0, 0]}}
    mass_kg: 3.0
    damping_Ns_per_m: 5.0
    friction_N: 2.0
    spring_N_per_m: 0
    preload_N: 0
    lower_m: 0
    upper_m: 0.40
    task: {target_m: 0.30, time_limit_s: 10, initial_direction: [0, -1, 0]}

  - name: sash                      # vertical, 5 kg, lifted 0.25 m against gravity
    type: prismatic
    axis: [0, 0, 1]
    handle: {point_m: [0.30, -0.65, 0.35]}
    body: {size_m: [0.50, 0.02, 0.30], pose: {xyz_m: [0.30, -0.72, 0.35], rpy_deg: [0, 0, 0]}}
    mass_kg: 5.0
    damping_Ns_per_m: 5.0
    friction_N: 2.0
    spring_N_per_m: 0
    preload_N: 0
    lower_m: 0
    upper_m: 0.35
    task: {target_m: 0.25, time_limit_s: 5, initial_direction: [0, 0, 1]}
