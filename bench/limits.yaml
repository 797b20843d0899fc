# Where the method stops working (the paper leaves "a careful assessment on convergence and limits"
# of the estimator to future work): one axis at a time around the shipped parameter set, each
# setting over 5 perturbed seeds. `ajar bench bench/limits.yaml`; format: bench/suites/README.md.
name: limits
groups:
  # The estimator (Sec. 2.1): its window N and its dead-band, under realistic sensor noise.
  - name: window
    world: ../worlds/kitchen.yaml
    mechanisms: [cupboard_left, drawer, crank, spring_cupboard]
    grid:
      estimator.window_size: [1, 10, 30, 100, 300, 1000, 3000]
    seeds: 5
    perturb: {mass: 0.2, damping: 0.2, friction: 0.2}
  - name: deadband
    world: ../worlds/kitchen.yaml
    mechanisms: [cupboard_left, drawer, crank, spring_cupboard]
    grid:
      estimator.deadband_m_per_s: [0, 0.001, 0.003, 0.01, 0.03, 0.1]
      faults.velocity_noise_deg_per_s: [0, 0.3, 3]
    seeds: 3
  # The set-point law's rates: kappa_d of eq. (6) and the joint stiffness K_q.
  - name: kappa
    world: ../worlds/kitchen.yaml
    mechanisms: [cupboard_left, drawer, sash, crank]
    grid:
      joint.kappa_d_N_per_s: [25, 50, 100, 200, 400, 800, 1600]
    seeds: 5
    perturb: {mass: 0.2, damping: 0.2, friction: 0.2}
  - name: stiffness
    world: ../worlds/kitchen.yaml
    mechanisms: [cupboard_left, drawer, sash, crank]
    grid:
      impedance.stiffness_Nm_per_rad: [50, 100, 250, 500, 1000, 2000]
    seeds: 5
    perturb: {mass: 0.2, damping: 0.2, friction: 0.2}
  # nu_d of eq. (4) on the mobile manipulator.
  - name: nu
    world: ../worlds/mobile.yaml
    mechanisms: [cupboard_door, drawer]
    grid:
      mobile.cartesian.nu_d_m_per_s: [0.02, 0.05, 0.1, 0.2, 0.4]
    seeds: 3
    perturb: {mass: 0.2, damping: 0.2, friction: 0.2}
  # The mechanism: radius, friction and spring spread wide by the random generator's ranges
  # (worlds/README.md, "Random mechanisms"); the JSON lines carry each draw's values.
  - name: random
    world: ../worlds/default.yaml
    random_mechanisms: {first_seed: 0, count: 60}
    seeds: 1
  # Friction and spring far beyond the shipped ones: perturbation at its widest.
  - name: friction-spring
    world: ../worlds/kitchen.yaml
    mechanisms: [drawer_stiff, spring_cupboard]
    seeds: 20
    perturb: {friction: 0.9, spring: 0.9, preload: 0.9}
