# sim/: everything around the paper's laws that a simulation needs, in five targets. Each may use
# only what is below it (README.md, "Architecture"); its include prefix is its own, so an include
# of a layer it does not link fails to compile.
#   ajar::sim       episode/   an episode as an object: approach, control loop, metrics, traces
#   ajar::physics   physics/   the Bullet world (the only Bullet user), wrist sensor, faults
#   ajar::scenario  scenario/  portable random numbers, random mechanisms
#   ajar::config    config/    the world, parameter and suite files: structs and one checked reader
#   ajar::robot     robot/     the robot side: controller interface, control stacks, joint layers,
#                              plugins; no simulator and no file reader (it could run on a real arm)
add_subdirectory(robot)
add_subdirectory(config)
add_subdirectory(scenario)
add_subdirectory(physics)
add_subdirectory(episode)
