# ajar's shipped controller parameters: one set for every world and mechanism (Sec. 3.1 of the
# paper: "without changing parameters"). Field reference: worlds/README.md.
pinv_damping: 0.01            # lambda of every damped pseudo-inverse, m
setpoint_limit_margin_deg: 2  # the virtual set-point q_d stays this far inside each joint limit
estimator:                    # Sec. 2.1
  window_size: 100            # N, samples (100 ms at 1 kHz)
  deadband_m_per_s: 0.003     # filtered hand speed below which the direction is not trusted
  fallback: last_valid        # last_valid | initial_axis
impedance:                    # tau = K_q (q_d - q) - D_q qdot + g(q)
  stiffness_Nm_per_rad: 500   # K_q on every joint
  damping_ratio: 0.7          # D_ii = 2 zeta sqrt(K_ii / (M^-1)_ii)
force_limit:                  # the commanded hand force never grows past limit_N
  limit_N: 60
  band_N: 5
null_space:                   # posture: ascend eq. (9) without adding hand force
  gain_per_s: 1.0
  max_speed_deg_per_s: 10     # and gently: self-motion adds no hand force only when slow
startup_search:               # ajar's addition to eqs. (6)-(7): a stalled start sweeps the guess
  enabled: true
  stall_time_s: 0.5           # force held at its limit this long with nothing moving...
  stall_scale: 0.1            # ...where "at its limit" is an exploration scale s <= this
  cone_rate_deg_per_s: 10     # ...then the direction leaves the guess on a cone widening this fast
  max_cone_deg: 150           # up to this half-angle
  azimuth_rate_deg_per_s: 90  # while turning around the guess this fast
  handover_travel_m: 0.02     # after this much hand travel the estimator leads for good
joint:                        # eqs. (6)-(7)
  kappa_d_N_per_s: 200
  k_cor_per_s: 50
follow:                       # the baseline: eqs. (4)-(5) on the Cartesian set-point, q_d by IK
  nu_d_m_per_s: 0.1
  k_cor_per_s: 50
