ajar_add_test(geometry_tests
  SOURCES kinematic_chain_test.cpp urdf_loader_test.cpp inverse_kinematics_test.cpp
          collision_world_test.cpp platform_test.cpp base_zone_test.cpp segment_box_test.cpp
          arm_collision_checker_test.cpp joint_trajectory_test.cpp approach_planner_test.cpp
          base_placement_test.cpp self_collision_test.cpp mesh_test.cpp tool_mount_test.cpp
  LIBS ajar::geometry ajar_test_support
  LABELS unit)
