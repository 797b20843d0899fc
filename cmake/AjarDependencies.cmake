# Third-party dependencies, all from Debian packages (scripts/install-deps.sh installs them).
# Each becomes an imported target named ajar_dep::<name>, so the layers link targets, never paths.
# Those of the libraries (AjarDependencyTargets.cmake) are found again by the installed package.

macro(ajar_find_dependency)
  find_package(${ARGV} REQUIRED)
endmacro()
include(${CMAKE_CURRENT_LIST_DIR}/AjarDependencyTargets.cmake)

# The ajar program's and the tests' own.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

if(AJAR_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(AJAR_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
