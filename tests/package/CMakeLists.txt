# The installed package stays usable: examples/pull_controller, built against a fresh install of
# this build tree, passes its task tests, and its plugin runs in `ajar run`.
add_test(NAME package_example_against_install
         COMMAND ${CMAKE_COMMAND} -DAJAR_BUILD_DIR=${CMAKE_BINARY_DIR} -DAJAR_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DAJAR_PROGRAM=$<TARGET_FILE:ajar>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/example_against_install.cmake)
# It installs and builds: run it alone, with a budget (about a minute on two busy cores).
set_tests_properties(package_example_against_install PROPERTIES
  LABELS e2e RUN_SERIAL TRUE TIMEOUT 300 ENVIRONMENT "TMPDIR=${AJAR_TEST_TMPDIR}")
