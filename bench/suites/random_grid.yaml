# Where the method works on mechanisms it was never told about: 300 random mechanisms (seeds
# 0-299 of worlds/random_mechanisms.yaml, in the default world's robot) times a 3 x 2 grid of the
# estimator's window N and the exploration rate kappa_d (1800 episodes). `ajar summary` pools
# them per kind and setting; `ajar plot sweep` draws a heat map per kind and every episode
# against its drawn values. Format: bench/suites/README.md.
name: random_grid
groups:
  - name: random
    world: ../../worlds/default.yaml
    random_mechanisms: {first_seed: 0, count: 300}
    grid:
      estimator.window_size: [10, 100, 1000]
      joint.kappa_d_N_per_s: [200, 400]
    seeds: 1
