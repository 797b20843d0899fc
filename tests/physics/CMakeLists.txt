# ajar::physics's tests: single Bullet scenes and the simulated sensor faults.
ajar_add_test(physics_tests
  SOURCES bullet_world_test.cpp sensor_faults_test.cpp
  LIBS ajar::physics ajar::config
  LABELS unit)
