# Sensor and actuator faults at the levels of real hardware (`ajar run --faults FILE`, or the same
# `faults:` section in a parameter file). Where the figures come from:
faults:
  encoder_noise_deg: 0.001        # ~2e-5 rad: link-side position sensing of torque-controlled arms
                                  # (the LWR's resolves well below 0.01 deg); UR-class absolute
                                  # encoders resolve 2^-18 of a turn (1.4e-3 deg)
  encoder_resolution_deg: 0.0014  # 2^-18 turn
  velocity_noise_deg_per_s: 0.3   # a filtered finite difference of such positions at 1 kHz
  ft_force_noise_N: 0.1           # six-axis wrist sensors (ATI Gamma, Robotiq FT 300): 0.05-0.1 N
  ft_torque_noise_Nm: 0.005       # 0.003-0.005 N m
  ft_force_bias_N: 1.0            # what remains of the offset a while after taring (drift)
  ft_torque_bias_Nm: 0.05
  joint_torque_noise_Nm: 0.1      # an LWR-class arm's joint torque sensors (strain gauges at each
  joint_torque_bias_Nm: 0.3       # joint): about 0.1 N m of noise, a few tenths of offset drift
  control_delay_cycles: 2         # 1-2 ms between measurement and command over a 1 kHz field bus
  torque_limit_scale: 1.0         # the motors reach the model's limits
