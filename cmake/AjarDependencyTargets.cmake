# The third-party libraries ajar's libraries link, found and wrapped as imported targets named
# ajar_dep::<name> (the layers link targets, never paths). Shared by the build (AjarDependencies.cmake)
# and the installed package (ajarConfig.cmake): ajar's libraries are static, so a project that links
# the installed ajar::sim needs the same libraries found the same way. The includer defines
# ajar_find_dependency(<find_package arguments>): find_package(... REQUIRED) in the build,
# find_dependency(...) in the package config.

ajar_find_dependency(Eigen3 3.4 NO_MODULE)

# Bullet: Debian's config exports no targets and a relative include dir, so build the target here
# from BULLET_ROOT_DIR. Double precision (-float64 libraries with BT_USE_DOUBLE_PRECISION) throughout.
ajar_find_dependency(Bullet CONFIG CONFIGS BulletConfig-float64.cmake)
if(NOT TARGET ajar_dep::bullet)
  add_library(ajar_dep::bullet INTERFACE IMPORTED)
  target_include_directories(ajar_dep::bullet SYSTEM INTERFACE "${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR}")
  target_compile_definitions(ajar_dep::bullet INTERFACE BT_USE_DOUBLE_PRECISION)
  foreach(lib BulletDynamics-float64 BulletCollision-float64 LinearMath-float64)
    find_library(AJAR_${lib}_LIB NAMES ${lib} PATHS "${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS}" REQUIRED)
    target_link_libraries(ajar_dep::bullet INTERFACE "${AJAR_${lib}_LIB}")
  endforeach()
endif()

ajar_find_dependency(fcl)  # imported target: fcl

# OMPL: OMPL_LIBRARIES names Boost .so files Debian does not install; link libompl.so alone.
if(NOT TARGET ajar_dep::ompl)
  find_library(AJAR_OMPL_LIB NAMES ompl REQUIRED)
  find_path(AJAR_OMPL_INCLUDE_DIR NAMES ompl/config.h PATHS /usr/include/ompl-1.5 REQUIRED)
  add_library(ajar_dep::ompl INTERFACE IMPORTED)
  target_include_directories(ajar_dep::ompl SYSTEM INTERFACE "${AJAR_OMPL_INCLUDE_DIR}")
  target_link_libraries(ajar_dep::ompl INTERFACE "${AJAR_OMPL_LIB}")
endif()

ajar_find_dependency(urdfdom)
if(NOT TARGET ajar_dep::urdfdom)
  add_library(ajar_dep::urdfdom INTERFACE IMPORTED)
  target_include_directories(ajar_dep::urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(ajar_dep::urdfdom INTERFACE ${urdfdom_LIBRARIES})
endif()

# TinyXML (urdfdom's own XML parser, so already there with it): the SRDF reader.
if(NOT TARGET ajar_dep::tinyxml)
  find_library(AJAR_TINYXML_LIB NAMES tinyxml REQUIRED)
  find_path(AJAR_TINYXML_INCLUDE_DIR NAMES tinyxml.h REQUIRED)
  add_library(ajar_dep::tinyxml INTERFACE IMPORTED)
  target_include_directories(ajar_dep::tinyxml SYSTEM INTERFACE "${AJAR_TINYXML_INCLUDE_DIR}")
  target_link_libraries(ajar_dep::tinyxml INTERFACE "${AJAR_TINYXML_LIB}")
endif()
# assimp: the collision meshes' reader (STL, OBJ, DAE), geometry's alone. Its config exports
# assimp::assimp.
ajar_find_dependency(assimp CONFIG)

ajar_find_dependency(yaml-cpp)  # imported target: yaml-cpp
