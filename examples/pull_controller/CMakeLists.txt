# A user project of ajar: its own controller, task tests over the kitchen, and the controller as a
# plugin for `ajar bench --controller-plugin`. Built only against an installed ajar:
#   cmake -S examples/pull_controller -B build-example -DCMAKE_PREFIX_PATH=<ajar's install prefix>
cmake_minimum_required(VERSION 3.22)
project(pull_controller LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(ajar 0.1 CONFIG REQUIRED COMPONENTS testing)

add_library(pull_controller STATIC pull_controller.cpp)
target_link_libraries(pull_controller PUBLIC ajar::ajar)
set_target_properties(pull_controller PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The plugin: a shared module that ajar loads with dlopen. It carries its own copy of what it uses
# of ajar (the static libraries are position-independent), so it needs nothing of the program
# that loads it but the entry point's structs.
add_library(pull_controller_plugin MODULE pull_plugin.cpp)
target_link_libraries(pull_controller_plugin PRIVATE pull_controller)
set_target_properties(pull_controller_plugin PROPERTIES CXX_VISIBILITY_PRESET hidden)

enable_testing()
include(GoogleTest)
add_executable(pull_controller_tests pull_controller_test.cpp)
target_link_libraries(pull_controller_tests PRIVATE pull_controller ajar::testing GTest::gtest_main)
gtest_discover_tests(pull_controller_tests DISCOVERY_TIMEOUT 60)
