# Third-party dependencies, all from Debian packages (scripts/install-deps.sh installs them).
# Each becomes an imported target named ajar_dep::<name>, so the layers link targets, never paths.

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Bullet: Debian's config exports no targets and a relative include dir, so build the target here
# from BULLET_ROOT_DIR. Double precision (-float64 libraries with BT_USE_DOUBLE_PRECISION) throughout.
find_package(Bullet REQUIRED CONFIG CONFIGS BulletConfig-float64.cmake)
add_library(ajar_dep_bullet INTERFACE)
target_include_directories(ajar_dep_bullet SYSTEM INTERFACE "${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR}")
target_compile_definitions(ajar_dep_bullet INTERFACE BT_USE_DOUBLE_PRECISION)
foreach(lib BulletDynamics-float64 BulletCollision-float64 LinearMath-float64)
  find_library(AJAR_${lib}_LIB NAMES ${lib} PATHS "${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS}" REQUIRED)
  target_link_libraries(ajar_dep_bullet INTERFACE "${AJAR_${lib}_LIB}")
endforeach()
add_library(ajar_dep::bullet ALIAS ajar_dep_bullet)

find_package(fcl REQUIRED)  # imported target: fcl

# OMPL: OMPL_LIBRARIES names Boost .so files Debian does not install; link libompl.so alone.
find_library(AJAR_OMPL_LIB NAMES ompl REQUIRED)
find_path(AJAR_OMPL_INCLUDE_DIR NAMES ompl/config.h PATHS /usr/include/ompl-1.5 REQUIRED)
add_library(ajar_dep_ompl INTERFACE)
target_include_directories(ajar_dep_ompl SYSTEM INTERFACE "${AJAR_OMPL_INCLUDE_DIR}")
target_link_libraries(ajar_dep_ompl INTERFACE "${AJAR_OMPL_LIB}")
add_library(ajar_dep::ompl ALIAS ajar_dep_ompl)

find_package(urdfdom REQUIRED)
add_library(ajar_dep_urdfdom INTERFACE)
target_include_directories(ajar_dep_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(ajar_dep_urdfdom INTERFACE ${urdfdom_LIBRARIES})
add_library(ajar_dep::urdfdom ALIAS ajar_dep_urdfdom)

find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

if(AJAR_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(AJAR_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
