# `cmake --install`: ajar as a CMake package (find_package(ajar CONFIG REQUIRED), target ajar::ajar).
#   include/ajar/{controller,geometry,robot,config,    the public headers (ajar::physics's, the
#                 scenario,sim,testing}/             simulator's internals, stay out)
#   lib/libajar_{controller,geometry,robot,config,scenario,physics,sim}.a, libajar_data.so,
#   libajar_testing.a
#   lib/cmake/ajar/                                   ajarConfig.cmake, version, targets, deps
#   share/ajar/                                       worlds/: robots, params, faults, the worlds
# Component `testing` (ajar::testing, the GoogleTest task-test helper) needs GTest.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(AJAR_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/ajar")

# The umbrella target a user links: the episode and, through it, every layer below.
add_library(ajar_umbrella INTERFACE)
set_target_properties(ajar_umbrella PROPERTIES EXPORT_NAME ajar)
target_link_libraries(ajar_umbrella INTERFACE ajar::sim ajar::scenario ajar::config ajar::robot
                                              ajar::controller ajar::geometry)
add_library(ajar::ajar ALIAS ajar_umbrella)

install(TARGETS ajar_controller ajar_geometry ajar_robot ajar_config ajar_scenario ajar_physics
                ajar_sim ajar_data ajar_umbrella
        EXPORT ajarTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT ajarTargets NAMESPACE ajar:: DESTINATION ${AJAR_INSTALL_CMAKEDIR})

install(DIRECTORY controller/include/ajar/controller geometry/include/ajar/geometry
                  sim/robot/include/ajar/robot sim/config/include/ajar/config
                  sim/scenario/include/ajar/scenario sim/episode/include/ajar/sim
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ajar FILES_MATCHING PATTERN "*.h")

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
