# ajar::sim's tests. `unit`: the robot's model of the world, the approach's plans, the episode's
# metrics, the trace file; `e2e`: whole episodes in Bullet, the program, controllers of one's own.
ajar_add_test(sim_tests
  SOURCES world_model_test.cpp approach_test.cpp episode_metrics_test.cpp trace_writer_test.cpp
          simulated_robot_test.cpp
  LIBS ajar::sim ajar::physics ajar_test_support
  LABELS unit)
# The metrics accumulator and the simulated robot are internal to ajar::sim (sim/episode/src).
target_include_directories(sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/sim/episode/src)
ajar_add_test(episode_tests
  SOURCES episode_test.cpp episode_step_test.cpp startup_search_test.cpp mobile_episode_test.cpp
          robustness_test.cpp approach_episode_test.cpp mobile_approach_episode_test.cpp
          user_robot_test.cpp panda_episode_test.cpp
  LIBS ajar::sim ajar_test_support
  LABELS e2e)
ajar_add_test(cli_tests
  SOURCES cli_test.cpp
  LIBS ajar::sim ajar_test_support
  LABELS e2e)
target_compile_definitions(cli_tests PRIVATE AJAR_BINARY="$<TARGET_FILE:ajar>")
add_dependencies(cli_tests ajar)
ajar_add_test(controller_interface_tests
  SOURCES controller_interface_test.cpp controller_plugin_test.cpp
  LIBS ajar::sim
  LABELS e2e)
foreach(kind IN LISTS AJAR_TEST_PLUGINS)
  string(TOUPPER ${kind} KIND)
  target_compile_definitions(controller_interface_tests PRIVATE
    AJAR_TEST_PLUGIN_${KIND}="$<TARGET_FILE:ajar_test_plugin_${kind}>")
  add_dependencies(controller_interface_tests ajar_test_plugin_${kind})
endforeach()
