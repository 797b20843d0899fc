# Side file of cabinet_door.urdf: what URDF cannot say. Positions and directions are in the
# cabinet's frame F (its base link): x out of the front, z up, +y on the right seen from the front.
# Field reference: worlds/README.md ("A mechanism from URDF").
handle:
  point_m: [0.07, -0.20, 0.0]       # the middle of the bar, 0.45 m from the hinge
  shape: {radius_m: 0.012, length_m: 0.15, pose: {xyz_m: [0.07, -0.20, 0.0], rpy_deg: [0, 0, 0]}}
damping_Nms_per_rad: 0.2
friction_Nm: 0.3
spring_Nm_per_rad: 0
preload_Nm: 0
task: {target_deg: 80, time_limit_s: 20, initial_direction: [1, 0, 0]}
