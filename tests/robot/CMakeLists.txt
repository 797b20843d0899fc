# ajar::robot's tests: one file per source file of sim/robot. They link the robot side and the
# two layers below it only (no ajar::config, no ajar::physics, no ajar::sim), so what they include
# is what a real robot's controller builds with; parameters are written in the tests, robots are
# tiny inline URDFs (or the shipped ones' URDFs, read by geometry/), values worked out by hand.
ajar_add_test(robot_tests
  SOURCES robot_model_test.cpp start_grasp_test.cpp joint_layers_test.cpp law_params_test.cpp
          setpoint_robot_controller_test.cpp mobile_robot_controller_test.cpp
          builtin_controllers_test.cpp
  LIBS ajar::robot ajar::controller ajar::geometry ajar_test_support
  LABELS unit)
