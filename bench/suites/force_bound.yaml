# The force bound on a task distribution (README "The force bound"): 1000 random mechanisms for
# the LWR with the shipped parameter file, then the window N of the estimator swept on 300 of
# them with lag compensation on and off. Seeds from 700000: no test uses them.
name: force_bound
groups:
  - name: random
    world: ../../worlds/default.yaml
    random_mechanisms: {first_seed: 700000, count: 1000}
    seeds: 1
  - name: window
    world: ../../worlds/default.yaml
    random_mechanisms: {first_seed: 700000, count: 300}
    grid:
      estimator.lag_compensation: [false, true]
      estimator.window_size: [25, 50, 100, 200]
    seeds: 1
