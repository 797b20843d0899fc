# ajar::robot's tests: the control stacks and the joint layers on the shipped robots' models.
ajar_add_test(robot_tests
  SOURCES law_params_test.cpp setpoint_robot_controller_test.cpp mobile_robot_controller_test.cpp
  LIBS ajar::robot ajar::config ajar::sim ajar::physics ajar_test_support
  LABELS unit)
