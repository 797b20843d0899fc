# The paper's Sec. 3 as a table (`ajar bench bench/paper.yaml`; format: bench/suites/README.md).
# Every cell runs 20 seeds, each seed perturbing the mechanism's mass, damping and friction by up
# to +-30 % (and a spring's stiffness and preload by +-20 %): "all test-runs", not one lucky one.
name: paper
groups:
  # Sec. 3.1: the admittance-controlled mobile manipulator, Cartesian control (eqs. 4-5) and the
  # base of Sec. 2.3, one parameter set, on a cupboard door, a drawer and a microwave. The paper:
  # "All mechanisms could be operated successfully in all test-runs."
  - name: mobile
    world: ../worlds/mobile.yaml
    mechanisms: [cupboard_door, drawer, microwave]
    seeds: 20
    perturb: {mass: 0.3, damping: 0.3, friction: 0.3}
  # Sec. 3.2: the LWR under joint impedance on a microwave door and on a drawer in horizontal and
  # in vertical configuration (the kitchen's 5 kg sash: "due to the mass, additional dynamic
  # constraints"), with the baseline "following the constrained trajectory" (follow) and with
  # eqs. (6)-(7) (joint). The paper: the baseline 100 % on the microwave but "leading often to
  # failure" on the vertical drawer; (6)-(7) "the same good performance for both test-cases".
  - name: lwr
    world: ../worlds/kitchen.yaml
    mechanisms: [microwave, drawer, sash]
    controllers: [follow, joint]
    seeds: 20
    perturb: {mass: 0.3, damping: 0.3, friction: 0.3, spring: 0.2, preload: 0.2}
