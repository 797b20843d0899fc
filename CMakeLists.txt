cmake_minimum_required(VERSION 3.22)
project(ajar VERSION 0.1.0 LANGUAGES CXX)

# Release with -O2 unless the user asks otherwise: the tests and benchmarks assume an optimised build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Release flags" FORCE)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# ajar's static libraries link into shared objects too: a controller plugin (controller_plugin.h)
# carries its own copy of the geometry and laws it uses.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(AJAR_STRICT "Treat compiler warnings as errors" OFF)
option(AJAR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AJAR_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
# OFF builds only controller/ and geometry/ (and their tests): for working on those layers alone.
option(AJAR_BUILD_SIM "Build sim/ and the ajar program" ON)
# AddressSanitizer and UndefinedBehaviorSanitizer on everything ajar compiles (CMakePresets.json,
# preset `sanitize`; scripts/sanitizers.sh). Any report fails the test that triggered it.
option(AJAR_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# The Python package (python/, pybind11). Off under the sanitizers: an ASan-built extension
# module does not load into an interpreter that was built without ASan.
if(AJAR_SANITIZE)
  set(ajar_build_python_default OFF)
else()
  set(ajar_build_python_default ON)
endif()
option(AJAR_BUILD_PYTHON "Build the Python package ajar (needs AJAR_BUILD_SIM)"
       ${ajar_build_python_default})
if(AJAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  # Eigen chooses its heap allocator by __SANITIZE_ADDRESS__ (Memory.h: its own aligned malloc under
  # ASan, glibc's already 16-byte aligned one otherwise). The system's OMPL was built without ASan,
  # so an Eigen matrix allocated by inline code compiled here was freed by OMPL's (ProjectionMatrix
  # in RealVectorStateSpace::setup: "free on address which was not malloc()-ed"). Keep glibc's.
  add_compile_definitions(AJAR_SANITIZE EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

include(GNUInstallDirs)  # the install layout (CMAKE_INSTALL_LIBDIR...), used by every layer
include(cmake/AjarDependencies.cmake)
include(cmake/AjarWarnings.cmake)
include(cmake/AjarLayers.cmake)

add_subdirectory(controller)
add_subdirectory(geometry)
if(AJAR_BUILD_SIM)
  add_subdirectory(sim)
  if(AJAR_BUILD_TESTS)
    add_subdirectory(testing)
  endif()
  add_subdirectory(bench)
  include(cmake/AjarInstall.cmake)
endif()

if(AJAR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AJAR_BUILD_SIM AND AJAR_BUILD_PYTHON)
  add_subdirectory(python)
endif()

ajar_check_layers()
