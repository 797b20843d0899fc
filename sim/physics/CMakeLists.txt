# ajar::physics: the simulated world, the simulator's truth. One Bullet Featherstone scene (arm,
# platform, mechanisms, furniture, grasp, compliant stops, wrist sensor) and the robot's imperfect
# senses (sensor_faults.h). The only target that includes Bullet, privately: its headers stay out
# of the interface.
ajar_add_layer(physics
  SOURCES
    src/arm_self_collision.cpp
    src/bullet_world.cpp
    src/bullet_world_impl.cpp
    src/mechanism_joint_limit.cpp
    src/preallocated_bullet.cpp
    src/reference_scene.cpp
    src/sensor_faults.cpp
  PUBLIC ajar::config ajar::scenario ajar::robot ajar::geometry ajar::controller
  PRIVATE ajar_dep::bullet)
