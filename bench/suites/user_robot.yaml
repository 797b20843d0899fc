# The test robot written the way public descriptions are (tests/data/iiwa_spheres: overlapping
# sphere collisions, an SRDF, a bare flange) on 300 random mechanisms, with the shipped parameter
# file (README "Your own robot"). Seeds from 810000: no test uses them.
name: user_robot
groups:
  - name: random
    world: ../../tests/data/iiwa_spheres/config/world.yaml
    random_mechanisms: {first_seed: 810000, count: 300}
    seeds: 1
  # The test robot wearing ajar's shipped parallel-jaw hand on its bare flange (robot.tool), the
  # handles 0.1 m further out for the longer hand (the ranges file says why).
  - name: random_hand
    world: ../../tests/data/iiwa_spheres/config/world_hand.yaml
    random_mechanisms: {first_seed: 810000, count: 300}
    random_ranges: ../../tests/data/iiwa_spheres/config/random_ranges_hand.yaml
    seeds: 1
