# ajar::scenario: tasks drawn at random (random_mechanism.h) from portable random numbers
# (portable_random.h): the same seed gives the same mechanism on every machine.
add_library(ajar_scenario
  src/portable_random.cpp
  src/random_mechanism.cpp
)
add_library(ajar::scenario ALIAS ajar_scenario)
set_target_properties(ajar_scenario PROPERTIES EXPORT_NAME scenario)
target_include_directories(ajar_scenario PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ajar_scenario PUBLIC ajar::config ajar::robot ajar::geometry ajar::controller)
ajar_set_warnings(ajar_scenario)
# A random mechanism's draw must come out the same on every machine: no fused multiply-add there.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/portable_random.cpp src/random_mechanism.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
endif()
