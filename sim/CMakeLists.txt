# ajar::sim: the Bullet world, the robot-side control stack, episodes and their metrics.
# The only layer that includes Bullet (privately: its headers stay out of sim's interface).
add_library(ajar_sim
  src/yaml_reader.cpp
  src/world_file.cpp
  src/bullet_world.cpp
  src/setpoint_robot_controller.cpp
  src/mobile_robot_controller.cpp
  src/joint_layers.cpp
  src/sensor_faults.cpp
  src/episode.cpp
  src/start_grasp.cpp
  src/random_mechanism.cpp
  src/world_model.cpp
  src/approach.cpp
)
add_library(ajar::sim ALIAS ajar_sim)
target_include_directories(ajar_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(ajar_sim
  PUBLIC ajar::controller ajar::geometry
  PRIVATE ajar_dep::bullet yaml-cpp)
# `robot.model: <name>` resolves to a URDF shipped here.
target_compile_definitions(ajar_sim PRIVATE AJAR_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/worlds/robots")
ajar_set_warnings(ajar_sim)
# A random mechanism's draw must come out the same on every machine: no fused multiply-add there.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/random_mechanism.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
endif()
