# ajar's shipped controller parameters: one set for every world and mechanism (Sec. 3.1 of the
# paper: "without changing parameters"). Field reference: worlds/README.md.
pinv_damping: 0.01            # lambda of every damped pseudo-inverse, m
setpoint_limit_margin_deg: 2  # the virtual set-point q_d stays this far inside each joint limit
estimator:                    # Sec. 2.1
  window_size: 100            # N, samples (100 ms at 1 kHz)
  deadband_m_per_s: 0.003     # filtered hand speed below which the direction is not trusted
  fallback: last_valid        # last_valid | initial_axis
  lag_compensation: true      # ajar's addition: extrapolate over the window's 50 ms delay
  reversal_guard: true        # ajar's addition: a bounce does not turn the estimate round
impedance:                    # tau = K_q (q_d - q) - D_q qdot + g(q)
  stiffness_Nm_per_rad: 500   # K_q on every joint
  damping_ratio: 0.7          # D_ii = 2 zeta sqrt(K_ii / (M^-1)_ii)
force_limit:                  # the hand force the law acts on never grows past limit_N
  limit_N: 60
  band_N: 5
null_space:                   # posture: ascend eq. (9) without adding hand force
  gain_per_s: 1.0
  max_speed_deg_per_s: 10     # and gently: self-motion adds no hand force only when slow
startup_search:               # ajar's addition to eqs. (6)-(7): a stalled start sweeps the guess
  enabled: true
  stall_time_s: 0.5           # force held at its limit this long with nothing moving...
  stall_scale: 0.1            # ...where "at its limit" is an exploration scale s <= this
  cone_rate_deg_per_s: 30     # ...then the direction leaves the guess on a cone widening this fast
  max_cone_deg: 150           # up to this half-angle
  azimuth_rate_deg_per_s: 90  # while turning around the guess this fast
  handover_travel_m: 0.02     # after this much hand travel the estimator leads for good
give_up:                      # ajar's addition: a robot that pushes and nothing moves stops
  time_s: 4.0                 # the hand within travel_m of one spot this long, and the force at its
  travel_m: 0.02              # limit (blocked) or the set-point at a joint limit (at-limit): give up
joint:                        # eqs. (6)-(7)
  kappa_d_N_per_s: 200
  k_cor_per_s: 200           # on the transmitted force: 50 left it 20-80 deg off d_hat on cranks
  measured_torque: true       # ajar's addition: act on the force the hand transmits
  forearm_clearance:          # ajar's addition: turn the forearm about the held hand towards d_hat,
    gain_per_s: 10            # off a door's turning panel (null_space's projection and speed)
    free_angle_deg: 45        # a forearm point within 45 deg of d_hat is left alone
    turn_radius_m: 0.5        # as fast as the hand's speed turns a 0.5 m panel (>= 10 deg/s)
follow:                       # the baseline: eqs. (4)-(5) on the Cartesian set-point, q_d by IK
  nu_d_m_per_s: 0.1
  k_cor_per_s: 50
approach:                     # a start from home (sim/approach.h): plan, reach, grasp
  standoff_m: 0.10            # the pre-grasp: the hand 10 cm back from the handle
  world_clearance_m: 0.02     # the planned path keeps 2 cm from the robot's model of the world
  self_clearance_m: 0.01      # and 1 cm between links
  grasp_clearance_m: 0.01     # the straight grasp line: 1 cm from all but the target mechanism
  motion_resolution_rad: 0.002  # motion checks every 0.002 rad (1 % of the extent let paths collide)
  planning_iterations: 1000   # RRTConnect's iterations: beyond them the episode ends no-path
  planning_time_s: 10.0       # a safety net only: reached first, the episode ends plan-timeout
  speed_fraction: 0.5         # of each joint's URDF speed limit
  max_acceleration_rad_per_s2: 2.0
mobile:                       # the mobile manipulator (Sec. 2.3, 3.1): admittance, eqs. (4)-(5), the base
  admittance:                 # eq. (3), isotropic; rotational stiffness zero (a damped force-follow)
    mass_kg: 4.0              # M_p
    damping_Ns_per_m: 120     # D_p (critical for K_p would be 2 sqrt(K_p M_p) = 80)
    stiffness_N_per_m: 400    # K_p: 60 N at 0.15 m of p_d - p
    rot_inertia_kgm2: 0.05    # M_r
    rot_damping_Nms_per_rad: 2  # D_r
  cartesian:                  # eqs. (4)-(5) on the set-point p_d
    nu_d_m_per_s: 0.1
    k_cor_per_s: 20
  force_limit:                # on the commanded static force K_p |p_d - p| (or the measured, below)
    limit_N: 60
    band_N: 5
  measured_force: true        # ajar's addition: the limit acts on the wrist sensor's hand force
  tracking:                   # the arm follows the admittance frame: its velocity plus gain x position error
    gain_per_s: 20
    max_error_m: 0.05         # C is held this close to the hand (a blocked arm does not wind it up)
    max_speed_m_per_s: 0.5    # the hand's commanded speed and angular rate, at most
    max_rate_deg_per_s: 90
  base:                       # Sec. 2.3
    enabled: true
    workspace:                # ascend eq. (9) by moving the base, the hand held still (eq. 8)
      mode: always            # always | near_limits (then also threshold and band)
      gain_m2_per_s: 20
      yaw_gain_rad2_per_s: 5
    repulsion:                # the critical zone's field: above eq. (9)
      influence_m: 0.15
      gain_m_per_s: 0.3
    obstacles:                # the platform kept from the robot's map of the world: above both
      influence_m: 0.15       # (ajar's addition; without it the base backs into the furniture)
      gain_m_per_s: 0.3
  zone:                       # the critical zone around the platform the arm must not enter
    shape: box                # box | cylinder | capsule | platform (worlds/README.md)
    margin_m: 0.10
    height_m: 0               # 0: the platform's top + margin
    first_link: 3             # links checked from the forearm on (the upper arm starts inside the zone)
