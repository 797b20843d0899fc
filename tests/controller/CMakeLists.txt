# Unit tests of ajar::controller: one test file per source file, plus the allocation check of a
# full control cycle. One executable; CTest runs its cases one by one.
ajar_add_test(controller_tests
  SOURCES
    constraint_estimator_test.cpp
    linear_algebra_test.cpp
    force_limit_test.cpp
    joint_limit_quality_test.cpp
    null_space_posture_test.cpp
    joint_setpoint_test.cpp
    cartesian_setpoint_test.cpp
    follow_setpoint_test.cpp
    joint_impedance_test.cpp
    direction_search_test.cpp
    stall_monitor_test.cpp
    admittance_test.cpp
    mobile_base_test.cpp
    control_cycle_alloc_test.cpp
  LIBS ajar::controller ajar_test_support
  LABELS unit)
