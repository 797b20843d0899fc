# ajar::sim: an episode (sim::Episode, Reset/Step; RunEpisode). It builds the simulated world from a
# world file's structs, plans and executes the approach on the robot's own models, steps the robot
# side and the physics, and measures the outcome from ground truth the robot never sees; traces of
# it. src/*.h are its internal headers (the metrics, the simulated robot's step, the approach's
# motions, the controller contract).
ajar_add_layer(sim
  SOURCES
    src/episode.cpp
    src/episode_controller.cpp
    src/episode_metrics.cpp
    src/simulated_robot.cpp
    src/approach_motion.cpp
    src/approach.cpp
    src/world_model.cpp
    src/trace_writer.cpp
  PUBLIC ajar::robot ajar::config ajar::scenario ajar::geometry ajar::controller
  PRIVATE ajar::physics)
