# `cmake --install`: ajar as a CMake package (find_package(ajar CONFIG REQUIRED), target ajar::ajar).
#   include/ajar/{controller,geometry,sim,testing}/   the public headers (an explicit list for sim:
#                                                     the simulator's internals stay out)
#   lib/libajar_{controller,geometry,sim}.a, libajar_data.so, libajar_testing.a
#   lib/cmake/ajar/                                   ajarConfig.cmake, version, targets, deps
#   share/ajar/                                       worlds/: robots, params, faults, the worlds
# Component `testing` (ajar::testing, the GoogleTest task-test helper) needs GTest.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(AJAR_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/ajar")

# The umbrella target a user links: the simulator and, through it, the laws and the geometry.
add_library(ajar_umbrella INTERFACE)
set_target_properties(ajar_umbrella PROPERTIES EXPORT_NAME ajar)
target_link_libraries(ajar_umbrella INTERFACE ajar::sim ajar::controller ajar::geometry)
add_library(ajar::ajar ALIAS ajar_umbrella)

install(TARGETS ajar_controller ajar_geometry ajar_sim ajar_data ajar_umbrella
        EXPORT ajarTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT ajarTargets NAMESPACE ajar:: DESTINATION ${AJAR_INSTALL_CMAKEDIR})

install(DIRECTORY controller/include/ajar/controller geometry/include/ajar/geometry
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ajar FILES_MATCHING PATTERN "*.h")
# sim's public headers; bullet_world.h, joint_layers.h, sensor_faults.h and start_grasp.h are the
# simulator's own and are not installed.
set(AJAR_SIM_PUBLIC_HEADERS
  config.h config_error.h controller_context.h controller_plugin.h data_dir.h episode.h mobile_robot_controller.h
  builtin_controllers.h random_mechanism.h robot_controller.h setpoint_robot_controller.h
  trace_writer.h world_file.h world_model.h)
list(TRANSFORM AJAR_SIM_PUBLIC_HEADERS PREPEND sim/include/ajar/sim/)
install(FILES ${AJAR_SIM_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ajar/sim)

if(TARGET ajar_testing)
  install(TARGETS ajar_testing EXPORT ajarTestingTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT ajarTestingTargets NAMESPACE ajar:: DESTINATION ${AJAR_INSTALL_CMAKEDIR})
  install(DIRECTORY testing/include/ajar/testing DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ajar
          FILES_MATCHING PATTERN "*.h")
endif()

install(DIRECTORY worlds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ajar)

configure_package_config_file(cmake/ajarConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/ajarConfig.cmake" INSTALL_DESTINATION ${AJAR_INSTALL_CMAKEDIR})
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/ajarConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/ajarConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/ajarConfigVersion.cmake"
              cmake/AjarDependencyTargets.cmake
        DESTINATION ${AJAR_INSTALL_CMAKEDIR})
