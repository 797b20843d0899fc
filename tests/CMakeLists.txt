include(GoogleTest)

# Every test's scratch files go below this build tree (TMPDIR), so two build trees' test runs at
# once (a second checkout's CI, say) never share a scratch folder.
set(AJAR_TEST_TMPDIR "${CMAKE_BINARY_DIR}/test-tmp")
file(MAKE_DIRECTORY "${AJAR_TEST_TMPDIR}")

# ajar_add_test(<name> SOURCES <files...> LIBS <targets...> [LABELS <labels...>])
# One GoogleTest executable, its cases registered with CTest one by one.
function(ajar_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE AJAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  ajar_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT "TMPDIR=${AJAR_TEST_TMPDIR}")
endfunction()

add_subdirectory(support)
add_subdirectory(controller)
add_subdirectory(geometry)
if(AJAR_BUILD_SIM)
  add_subdirectory(plugins)
  add_subdirectory(robot)
  add_subdirectory(config)
  add_subdirectory(scenario)
  add_subdirectory(physics)
  add_subdirectory(sim)
  add_subdirectory(testing)
  add_subdirectory(bench)
  add_subdirectory(replay)
  add_subdirectory(package)
endif()
