# ajar::testing: end-to-end task tests for GoogleTest users (task_test.h). Installed with the
# package's component `testing`.
add_library(ajar_testing STATIC src/task_test.cpp)
add_library(ajar::testing ALIAS ajar_testing)
set_target_properties(ajar_testing PROPERTIES EXPORT_NAME testing)
target_include_directories(ajar_testing PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ajar_testing PUBLIC ajar::sim GTest::gtest)
ajar_set_warnings(ajar_testing)
