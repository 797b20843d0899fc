# ajar::controller: the paper's control laws as pure functions of plain state. Eigen only. (Also
# ajar::ConfigError, the one error type of every layer: this is the bottom one.)
ajar_add_layer(controller
  SOURCES
    src/config_error.cpp
    src/constraint_estimator.cpp
    src/linear_algebra.cpp
    src/force_limit.cpp
    src/joint_limit_quality.cpp
    src/null_space_posture.cpp
    src/joint_setpoint.cpp
    src/cartesian_setpoint.cpp
    src/follow_setpoint.cpp
    src/joint_impedance.cpp
    src/direction_search.cpp
    src/stall_monitor.cpp
    src/admittance.cpp
    src/mobile_base.cpp
  PUBLIC Eigen3::Eigen)
# Lets tests forbid heap allocation around a control cycle (Eigen::internal::set_is_malloc_allowed);
# it costs nothing where nothing allocates.
target_compile_definitions(ajar_controller PUBLIC EIGEN_RUNTIME_NO_MALLOC)
