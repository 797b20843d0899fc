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
  src/builtin_controllers.cpp
  src/controller_plugin.cpp
  src/episode.cpp
  src/trace_writer.cpp
  src/start_grasp.cpp
  src/random_mechanism.cpp
  src/world_model.cpp
  src/approach.cpp
)
add_library(ajar::sim ALIAS ajar_sim)
set_target_properties(ajar_sim PROPERTIES EXPORT_NAME sim)
target_include_directories(ajar_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(ajar_sim
  PUBLIC ajar::controller ajar::geometry
  PRIVATE ajar_dep::bullet yaml-cpp ${CMAKE_DL_LIBS}
  PUBLIC ajar::data)
ajar_set_warnings(ajar_sim)
# A random mechanism's draw must come out the same on every machine: no fused multiply-add there.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/random_mechanism.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
endif()

# ajar::data: where the shipped data is (data_dir.h). A shared library, the only one: it finds the
# installation it belongs to from its own path (<libdir>/../share/ajar), which a static library
# linked into a user's program cannot; in a build tree it falls back to the source tree's worlds/.
file(RELATIVE_PATH ajar_data_from_libdir "${CMAKE_INSTALL_FULL_LIBDIR}"
     "${CMAKE_INSTALL_FULL_DATADIR}/ajar")
add_library(ajar_data SHARED src/data_dir.cpp)
add_library(ajar::data ALIAS ajar_data)
set_target_properties(ajar_data PROPERTIES EXPORT_NAME data VERSION ${PROJECT_VERSION}
                                           SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(ajar_data PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(ajar_data PRIVATE
  AJAR_DATA_DIR_FROM_LIBDIR="${ajar_data_from_libdir}"
  AJAR_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/worlds")
target_link_libraries(ajar_data PRIVATE ${CMAKE_DL_LIBS})
ajar_set_warnings(ajar_data)
