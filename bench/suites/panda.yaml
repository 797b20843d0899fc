# The Panda-class arm (worlds/robots/panda.urdf, mesh collision hulls) on 300 random mechanisms
# (seeds 0-299 of worlds/random_mechanisms.yaml), each alone before the arm at the base pose of
# worlds/kitchen_panda.yaml, with the shipped parameter file, and on every kitchen mechanism from
# the grasped start and from home. Not part of ctest (300 episodes); figures in README.md.
# Format: bench/suites/README.md.
name: panda
groups:
  - name: random
    world: ../../worlds/kitchen_panda.yaml
    random_mechanisms: {first_seed: 0, count: 300}
    seeds: 1
  - name: kitchen
    world: ../../worlds/kitchen_panda.yaml
    mechanisms: all
    seeds: 1
  - name: kitchen-home
    world: ../../worlds/kitchen_panda.yaml
    mechanisms: all
    start: home
    seeds: 1
