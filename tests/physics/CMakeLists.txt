# ajar::physics's tests: single Bullet scenes (the mobile manipulator's among them) and the simulated
# sensor faults.
ajar_add_test(physics_tests
  SOURCES bullet_world_test.cpp sensor_faults_test.cpp mobile_arm_test.cpp
          reference_scene_test.cpp
  LIBS ajar::physics ajar::config ajar_test_support
  LABELS unit)
