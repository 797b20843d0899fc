# `ajar bench` without a suite: a short sweep over both robots (80 episodes, about 10 s on two free
# cores). Format: bench/suites/README.md.
name: default
groups:
  - name: kitchen                     # the LWR under eqs. (6)-(7) on every kitchen mechanism
    world: ../../worlds/kitchen.yaml
    mechanisms: all
    controllers: [joint]
    seeds: 5
    perturb: {mass: 0.2, damping: 0.2, friction: 0.2, spring: 0.1, preload: 0.1}
  - name: kitchen-follow              # the baseline on a door, a drawer and the heavy sash
    world: ../../worlds/kitchen.yaml
    mechanisms: [cupboard_left, drawer, sash]
    controllers: [follow]
    seeds: 5
    perturb: {mass: 0.2, damping: 0.2, friction: 0.2, spring: 0.1, preload: 0.1}
  - name: mobile                      # the mobile manipulator's tasks, Cartesian control
    world: ../../worlds/mobile.yaml
    mechanisms: all
    seeds: 5
    perturb: {mass: 0.2, damping: 0.2, friction: 0.2, spring: 0.1, preload: 0.1}
