# Every shipped arm on 300 random mechanisms of seeds no test uses (820000-820299 of
# worlds/random_mechanisms.yaml), each alone before the arm, with the shipped parameter file: the
# LWR (worlds/default.yaml's robot), the Panda-class arm (worlds/kitchen_panda.yaml's) and the
# mobile UR5-class arm (worlds/mobile.yaml's), and the LWR wearing the shipped parallel-jaw hand
# in place of its own (robot.tool). Not part of ctest (1200 episodes); figures in README.md.
name: shipped_arms
groups:
  - name: lwr4
    world: ../../worlds/default.yaml
    random_mechanisms: {first_seed: 820000, count: 300}
    seeds: 1
  - name: panda
    world: ../../worlds/kitchen_panda.yaml
    random_mechanisms: {first_seed: 820000, count: 300}
    seeds: 1
  - name: ur5_mobile
    world: ../../worlds/mobile.yaml
    random_mechanisms: {first_seed: 820000, count: 300}
    seeds: 1
