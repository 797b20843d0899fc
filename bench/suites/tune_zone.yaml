# The tasks `ajar tune-zone` tunes the critical zone on by default (bench/tune_zone.h): the mobile
# manipulator's three tasks of worlds/mobile.yaml, nine of the kitchen's from home, and random
# mechanisms from worlds/random_mechanisms_mobile.yaml, ranges that bring the arm to the platform
# (handles low and close, drawers pulled towards it, doors swinging into it). tune-zone crosses
# every group with its settings (margin x gain by default); its held-out check draws further
# random mechanisms from the seeds after these. Format: bench/suites/README.md.
name: tune_zone
groups:
  - name: mobile
    world: ../../worlds/mobile.yaml
    mechanisms: all
    seeds: 1
  - name: kitchen_mobile              # from home; its drawer (pulled along -y beside the robot)
    world: ../../worlds/kitchen_mobile.yaml   # ends no-ik from there whatever the zone: left out
    mechanisms: [cupboard_left, cupboard_right, sash, drawer_stiff, microwave, oven, pantry_door,
                 spring_cupboard, crank]
    start: home
    seeds: 1
  - name: close
    world: ../../worlds/mobile.yaml
    random_mechanisms: {first_seed: 0, count: 20}
    random_ranges: ../../worlds/random_mechanisms_mobile.yaml
    seeds: 1
