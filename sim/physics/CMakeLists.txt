# ajar::physics: the simulated world, the simulator's truth. One Bullet Featherstone scene (arm,
# platform, mechanisms, furniture, grasp, compliant stops, wrist sensor) and the robot's imperfect
# senses (sensor_faults.h). The only target that includes Bullet, privately: its headers stay out
# of the interface.
add_library(ajar_physics
  src/bullet_world.cpp
  src/bullet_world_impl.cpp
  src/mechanism_joint_limit.cpp
  src/sensor_faults.cpp
)
add_library(ajar::physics ALIAS ajar_physics)
set_target_properties(ajar_physics PROPERTIES EXPORT_NAME physics)
target_include_directories(ajar_physics PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ajar_physics
  PUBLIC ajar::config ajar::scenario ajar::robot ajar::geometry ajar::controller
  PRIVATE ajar_dep::bullet)
ajar_set_warnings(ajar_physics)
