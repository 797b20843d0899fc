# The LWR from its home on every kitchen mechanism: plan the approach (OMPL), follow it under
# joint impedance, grasp, then open under eqs. (6)-(7); 3 perturbed seeds each (30 episodes).
# Format: bench/suites/README.md.
name: from_home
groups:
  - name: kitchen-home
    world: ../../worlds/kitchen.yaml
    mechanisms: all
    controllers: [joint]
    start: home
    seeds: 3
    perturb: {mass: 0.2, damping: 0.2, friction: 0.2, spring: 0.1, preload: 0.1}
