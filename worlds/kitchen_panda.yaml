# ajar's kitchen with the Panda-class arm (worlds/robots/panda.urdf, mesh collision hulls): the same
# U-shaped kitchen as worlds/kitchen.yaml, the same mechanisms and furniture; only the robot differs.
# Field reference: worlds/README.md.
gravity_m_per_s2: [0, 0, -9.81]
time_step_s: 0.001
params: params/default.yaml

robot:
  model: panda
  base_pose: {xyz_m: [0, 0, 0], rpy_deg: [0, 0, 0]}
  seed_posture_deg: [0, 20, 0, -100, 0, 155, 45]   # IK seed for the grasped start
  home_deg: [0, -45, 0, -135, 0, 90, 45]           # the start from home: Franka's "ready" pose

furniture:
  - name: cupboard_left_carcass       # behind the left door, 5 mm clear of the closed panel
    size_m: [0.40, 0.50, 0.60]
    pose: {xyz_m: [1.035, 0.20, 0.55], rpy_deg: [0, 0, 0]}
  - name: microwave_carcass           # on a shelf, its front 6 cm proud of the drawers
    size_m: [0.35, 0.30, 0.27]
    pose: {xyz_m: [0.095, 0.915, 0.72], rpy_deg: [0, 0, 0]}
  - name: oven_carcass
    size_m: [0.50, 0.40, 0.55]
    pose: {xyz_m: [-0.35, 1.025, 0.425], rpy_deg: [0, 0, 0]}
  - name: pantry_carcass              # behind the damping-heavy door
    size_m: [0.40, 0.50, 0.60]
    pose: {xyz_m: [-1.035, 0.50, 0.55], rpy_deg: [0, 0, 0]}
  - name: spring_cupboard_carcass
    size_m: [0.45, 0.40, 0.60]
    pose: {xyz_m: [-0.375, -0.935, 0.55], rpy_deg: [0, 0, 0]}
  - name: crank_backplate
    size_m: [0.04, 0.40, 0.40]
    pose: {xyz_m: [-0.64, -0.25, 0.50], rpy_deg: [0, 0, 0]}

mechanisms:
  - name: cupboard_left               # hinged on the left (seen from the robot), handle 0.45 m out
    type: revolute
    axis_point_m: [0.81, 0.45, 0.55]  # on the panel's front face
    axis: [0, 0, -1]                  # positive rotation swings the free edge towards the robot
    handle:
      point_m: [0.75, 0.0, 0.55]      # the middle of a vertical bar 6 cm proud of the panel
      shape: {radius_m: 0.012, length_m: 0.15, pose: {xyz_m: [0.75, 0.0, 0.55], rpy_deg: [0, 0, 0]}}
    body: {size_m: [0.02, 0.50, 0.60], pose: {xyz_m: [0.82, 0.20, 0.55], rpy_deg: [0, 0, 0]}}
    mass_kg: 3.0
    damping_Nms_per_rad: 0.2
    friction_Nm: 0.3
    spring_Nm_per_rad: 0
    preload_Nm: 0
    lower_deg: 0
    upper_deg: 120
    task: {target_deg: 80, time_limit_s: 20, initial_direction: [-1, 0, 0]}

  - name: cupboard_right              # from URDF: hinged on the right, carcass included
    urdf: furniture/cabinet_door.urdf
    side: furniture/cabinet_door.yaml
    pose: {xyz_m: [0.82, -0.35, 0.55], rpy_deg: [0, 0, 180]}   # its front faces the robot

  - name: drawer                      # horizontal, pulled along -y, beside the robot
    type: prismatic
    axis: [0, -1, 0]
    handle:
      point_m: [0.25, 0.80, 0.45]
      shape: {radius_m: 0.012, length_m: 0.20, pose: {xyz_m: [0.25, 0.80, 0.45], rpy_deg: [0, 90, 0]}}
    body: {size_m: [0.40, 0.40, 0.15], pose: {xyz_m: [0.25, 1.06, 0.45], rpy_deg: [0, 0, 0]}}
    mass_kg: 3.0
    damping_Ns_per_m: 5.0
    friction_N: 2.0
    spring_N_per_m: 0
    preload_N: 0
    lower_m: 0
    upper_m: 0.40
    task: {target_m: 0.30, time_limit_s: 10, initial_direction: [0, -1, 0]}

  - name: sash                        # vertical, 5 kg, lifted 0.25 m against gravity
    type: prismatic
    axis: [0, 0, 1]
    handle:
      point_m: [0.30, -0.65, 0.35]
      shape: {radius_m: 0.012, length_m: 0.20, pose: {xyz_m: [0.30, -0.65, 0.35], rpy_deg: [0, 90, 0]}}
    body: {size_m: [0.50, 0.02, 0.30], pose: {xyz_m: [0.30, -0.72, 0.35], rpy_deg: [0, 0, 0]}}
    mass_kg: 5.0
    damping_Ns_per_m: 5.0
    friction_N: 2.0
    spring_N_per_m: 0
    preload_N: 0
    lower_m: 0
    upper_m: 0.35
    task: {target_m: 0.25, time_limit_s: 5, initial_direction: [0, 0, 1]}

  - name: drawer_stiff                # friction-heavy: 15 N of Coulomb friction, under the drawer
    type: prismatic
    axis: [0, -1, 0]
    handle:
      point_m: [0.25, 0.80, 0.22]
      shape: {radius_m: 0.012, length_m: 0.20, pose: {xyz_m: [0.25, 0.80, 0.22], rpy_deg: [0, 90, 0]}}
    body: {size_m: [0.40, 0.40, 0.15], pose: {xyz_m: [0.25, 1.06, 0.22], rpy_deg: [0, 0, 0]}}
    mass_kg: 4.0
    damping_Ns_per_m: 5.0
    friction_N: 15.0
    spring_N_per_m: 0
    preload_N: 0
    lower_m: 0
    upper_m: 0.40
    task: {target_m: 0.25, time_limit_s: 10, initial_direction: [0, -1, 0]}

  - name: microwave                   # hinged on the left, 0.30 m radius, above the drawers
    type: revolute
    axis_point_m: [-0.08, 0.74, 0.72]
    axis: [0, 0, -1]
    handle:
      point_m: [0.22, 0.70, 0.72]
      shape: {radius_m: 0.010, length_m: 0.12, pose: {xyz_m: [0.22, 0.70, 0.72], rpy_deg: [0, 0, 0]}}
    body: {size_m: [0.35, 0.02, 0.25], pose: {xyz_m: [0.095, 0.75, 0.72], rpy_deg: [0, 0, 0]}}
    mass_kg: 1.5
    damping_Nms_per_rad: 0.1
    friction_Nm: 0.2
    spring_Nm_per_rad: 0
    preload_Nm: 0
    lower_deg: 0
    upper_deg: 110
    task: {target_deg: 70, time_limit_s: 15, initial_direction: [0, -1, 0]}

  - name: oven                        # drop-down door: horizontal hinge at the bottom; its weight
    type: revolute                    # pulls it open, a counterbalance spring a little more shut
    axis_point_m: [-0.35, 0.80, 0.20]
    axis: [1, 0, 0]                   # positive rotation tips the top towards the robot
    handle:
      point_m: [-0.35, 0.75, 0.60]
      shape: {radius_m: 0.012, length_m: 0.30, pose: {xyz_m: [-0.35, 0.75, 0.60], rpy_deg: [0, 90, 0]}}
    body: {size_m: [0.50, 0.02, 0.45], pose: {xyz_m: [-0.35, 0.81, 0.425], rpy_deg: [0, 0, 0]}}
    mass_kg: 4.0
    damping_Nms_per_rad: 0.5
    friction_Nm: 0.3
    spring_Nm_per_rad: 10.0           # with the preload: 3.3 N m net shut at 60 deg, 8 N at the handle
    preload_Nm: 0.5
    lower_deg: 0
    upper_deg: 90
    task: {target_deg: 60, time_limit_s: 15, initial_direction: [0, -1, 0]}

  - name: pantry_door                 # damping-heavy: 15 N m s/rad (75x the other doors), hinged
                                      # in the back-left corner
    type: revolute
    axis_point_m: [-0.81, 0.75, 0.55]
    axis: [0, 0, 1]
    handle:
      point_m: [-0.75, 0.30, 0.55]
      shape: {radius_m: 0.012, length_m: 0.15, pose: {xyz_m: [-0.75, 0.30, 0.55], rpy_deg: [0, 0, 0]}}
    body: {size_m: [0.02, 0.50, 0.60], pose: {xyz_m: [-0.82, 0.50, 0.55], rpy_deg: [0, 0, 0]}}
    mass_kg: 3.0
    damping_Nms_per_rad: 15.0
    friction_Nm: 0.3
    spring_Nm_per_rad: 0
    preload_Nm: 0
    lower_deg: 0
    upper_deg: 120
    task: {target_deg: 70, time_limit_s: 20, initial_direction: [1, 0, 0]}

  - name: spring_cupboard             # closes itself: torsional spring with preload
    type: revolute
    axis_point_m: [-0.15, -0.71, 0.55]
    axis: [0, 0, -1]
    handle:
      point_m: [-0.55, -0.65, 0.55]
      shape: {radius_m: 0.012, length_m: 0.15, pose: {xyz_m: [-0.55, -0.65, 0.55], rpy_deg: [0, 0, 0]}}
    body: {size_m: [0.45, 0.02, 0.60], pose: {xyz_m: [-0.375, -0.72, 0.55], rpy_deg: [0, 0, 0]}}
    mass_kg: 3.0
    damping_Nms_per_rad: 0.2
    friction_Nm: 0.3
    spring_Nm_per_rad: 1.5            # with the preload: 3.1 N m at 60 deg, 8 N at the handle
    preload_Nm: 1.5
    lower_deg: 0
    upper_deg: 110
    task: {target_deg: 60, time_limit_s: 20, initial_direction: [0, 1, 0]}

  - name: crank                       # continuous: a wheel on the back wall, knob 0.12 m out
    type: continuous
    axis_point_m: [-0.60, -0.25, 0.50]
    axis: [-1, 0, 0]                  # positive rotation moves the knob at the top towards +y
    handle:
      point_m: [-0.54, -0.25, 0.62]   # the end of the knob
      shape: {radius_m: 0.015, length_m: 0.06, pose: {xyz_m: [-0.565, -0.25, 0.62], rpy_deg: [0, 90, 0]}}
    body: {radius_m: 0.15, length_m: 0.03, pose: {xyz_m: [-0.60, -0.25, 0.50], rpy_deg: [0, 90, 0]}}
    mass_kg: 1.0
    damping_Nms_per_rad: 0.2
    friction_Nm: 0.5
    spring_Nm_per_rad: 0
    preload_Nm: 0
    task: {target_turns: 1, time_limit_s: 30, initial_direction: [0, 1, 0]}
