# The mobile manipulator (worlds/mobile.yaml's UR5-class arm on its omnidirectional base) in ajar's
# kitchen: every mechanism of kitchen.yaml, the robot starting where the LWR stands. From home it
# places its base for each task, drives there and approaches the handle (sim/approach.h); a start
# on the handle has no base pose of its own here (tasks carry none), so it starts from home.
# Field reference: worlds/README.md.
gravity_m_per_s2: [0, 0, -9.81]
time_step_s: 0.001
params: params/default.yaml
scene: kitchen.yaml             # its furniture and mechanisms

robot:
  model: ur5_mobile
  base_pose: {xyz_m: [-0.10, 0.0, 0], rpy_deg: [0, 0, 0]}   # the kitchen's middle
  seed_posture_deg: [-21, -104, 95, 9, 69, 0]   # the URDF's ready posture
  home_deg: [0, -130, 130, -90, 90, 0]          # the arm tucked above the platform's front
  mobile_base:
    max_speed_m_per_s: 0.3
    max_yaw_rate_deg_per_s: 30
    max_accel_m_per_s2: 0.5
    max_yaw_accel_deg_per_s2: 60
    max_force_N: 2000
    max_torque_Nm: 500
  servo:
    bandwidth_hz: 15
    damping_ratio: 1.0
    max_tracking_error_deg: 3
