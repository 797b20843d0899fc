# The shipped ranges of random mechanisms (worlds/random_mechanisms.yaml) for the test robot wearing
# the shipped parallel-jaw hand (world_hand.yaml): the hand puts the grasp point 0.095 m beyond the
# bare flange, and a handle held with the hand level and that close to the base is out of the arm's
# reach (its elbow folds only so far), so the handles stand 0.1 m further out. Every other value is
# the shipped one.
kinds:                            # relative weights (need not sum to 1; at least one > 0)
  weight_side_door: 0.30          # vertical hinge, on the left or right
  weight_flap_door: 0.15          # horizontal hinge, below (drop-down) or above (lift-up flap)
  weight_drawer: 0.25             # pulled horizontally
  weight_sash: 0.15               # a vertical drawer, lifted against gravity
  weight_crank: 0.15              # a continuous revolute joint
  left_hinge_probability: 0.5     # side doors: hinge on the robot's left
  hinge_below_probability: 0.5    # flap doors: hinge below the handle
placement:
  handle_distance_m: [0.55, 0.85] # from the base's vertical axis (shipped: [0.45, 0.75]): the hand puts the grasp point 0.095 m further out
  handle_height_m: [0.15, 0.75]   # above the base origin
  handle_azimuth_max_deg: 60      # the handle within this angle of forward
  front_yaw_max_deg: 20           # the mechanism's front faces the base within this angle
  handle_proud_m: [0.04, 0.07]    # the handle point in front of the body's front face
  handle_bar_radius_m: 0.012      # the handle bar (a crank: its knob)
  handle_bar_length_m: [0.10, 0.20]
side_door:
  handle_radius_m: [0.25, 0.60]   # the handle's distance from the hinge axis
  edge_margin_m: [0.03, 0.08]     # the panel reaches this far past the handle
  extent_along_hinge_m: [0.35, 0.80]  # the panel's height
  thickness_m: 0.02
  mass_kg: [1.0, 6.0]
  damping_Nms_per_rad: [0.0, 1.0]
  friction_Nm: [0.0, 1.5]
  spring_Nm_per_rad: [0.0, 3.0]   # towards closed
  preload_Nm: [0.0, 1.5]          # the spring's torque when closed
  target_deg: [45, 80]            # the task's opening
  upper_beyond_target_deg: 20     # the hard stop lies this far past the target
flap_door:
  handle_radius_m: [0.25, 0.45]
  edge_margin_m: [0.03, 0.08]
  extent_along_hinge_m: [0.35, 0.60]  # the panel's width
  thickness_m: 0.02
  mass_kg: [0.5, 3.0]
  damping_Nms_per_rad: [0.0, 1.0]
  friction_Nm: [0.0, 1.5]
  spring_Nm_per_rad: [0.0, 3.0]
  preload_Nm: [0.0, 1.5]
  target_deg: [45, 80]
  upper_beyond_target_deg: 20
drawer:
  depth_m: [0.30, 0.50]           # along the face normal
  width_m: [0.30, 0.60]
  height_m: [0.10, 0.25]
  mass_kg: [0.5, 5.0]
  damping_Ns_per_m: [0.0, 10.0]
  friction_N: [0.0, 8.0]
  spring_N_per_m: [0.0, 20.0]     # towards closed
  preload_N: [0.0, 5.0]           # the spring's force when closed
  target_m: [0.15, 0.30]
  upper_beyond_target_m: 0.05
sash:
  depth_m: [0.02, 0.02]           # the sash's thickness
  width_m: [0.30, 0.60]
  height_m: [0.20, 0.40]
  mass_kg: [0.5, 3.0]
  damping_Ns_per_m: [0.0, 10.0]
  friction_N: [0.0, 4.0]
  spring_N_per_m: [0.0, 10.0]
  preload_N: [0.0, 3.0]
  target_m: [0.15, 0.30]
  upper_beyond_target_m: 0.05
crank:
  radius_m: [0.08, 0.15]          # hub axis to the handle point
  arm_width_m: 0.03               # the arm also reaches this far past hub and handle
  arm_thickness_m: 0.02           # along the crank's axis
  mass_kg: [0.2, 1.0]
  damping_Nms_per_rad: [0.0, 0.2]
  friction_Nm: [0.1, 1.0]
  target_turns: [0.5, 1.0]
  vertical_axis_probability: 0.5  # else the axis is horizontal, facing the robot
task:
  initial_direction_max_error_deg: 30  # the first guess: uniform on this cap around the true tangent
  time_limit_base_s: 5            # time_limit_s = base + per_m * the handle's path to the target
  time_limit_per_m_s: 20
checks:                           # a draw that fails one is redrawn
  max_force_share: 0.6            # weight + friction + spring at the handle: this share of force_limit.limit_N
  reach_margin_m: 0.05            # the start grasp solvable this much further out at closed and target
  reach_path_step_deg: 10         # and along the handle's path, every this many degrees
  reach_path_step_m: 0.05         # or metres
  base_clearance_m: 0.25          # the body keeps this far from the base's vertical axis
  max_attempts: 200               # draws before giving up
