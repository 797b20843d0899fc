# ajar::robot's tests without the simulator: they link the robot side and the two layers below it
# only (no ajar::config, no ajar::physics, no ajar::sim), so what they include is what a real
# robot's controller would build with. Tiny robots written inline, values worked out by hand.
ajar_add_test(robot_tests
  SOURCES robot_model_test.cpp start_grasp_test.cpp joint_layers_test.cpp law_params_test.cpp
          setpoint_robot_controller_test.cpp
  LIBS ajar::robot ajar::controller ajar::geometry ajar_test_support
  LABELS unit)
# The mobile manipulator's control stack on the shipped robot's world.
ajar_add_test(robot_sim_tests
  SOURCES mobile_robot_controller_test.cpp
  LIBS ajar::robot ajar::config ajar::sim ajar::physics ajar_test_support
  LABELS unit)
