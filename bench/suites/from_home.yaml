# From home. The LWR on every kitchen mechanism: plan the approach (OMPL), follow it under joint
# impedance, grasp, then open under eqs. (6)-(7). The mobile manipulator on its three and on every
# kitchen mechanism: place the base, drive there, plan and follow the arm's approach, grasp, open
# under eqs. (4)-(5). 3 perturbed seeds each (69 episodes).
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
  - name: mobile-home
    world: ../../worlds/mobile.yaml
    mechanisms: all
    controllers: [cartesian]
    start: home
    seeds: 3
    perturb: {mass: 0.2, damping: 0.2, friction: 0.2}
  - name: mobile-kitchen-home
    world: ../../worlds/kitchen_mobile.yaml
    mechanisms: all
    controllers: [cartesian]
    start: home
    seeds: 3
    perturb: {mass: 0.2, damping: 0.2, friction: 0.2, spring: 0.1, preload: 0.1}
