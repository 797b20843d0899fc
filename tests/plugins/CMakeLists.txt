# Tiny controller plugins, good and bad, for tests/sim/controller_plugin_test.cpp and the sweeps
# (tests/bench/).
set(AJAR_TEST_PLUGINS hold nan wrong_size wrong_abi no_entry_point throwing_create segv_update
    throwing_update)
foreach(kind IN LISTS AJAR_TEST_PLUGINS)
  add_library(ajar_test_plugin_${kind} MODULE test_plugin.cpp)
  string(TOUPPER ${kind} KIND)
  target_compile_definitions(ajar_test_plugin_${kind} PRIVATE AJAR_TEST_PLUGIN_${KIND})
  target_link_libraries(ajar_test_plugin_${kind} PRIVATE ajar::sim)
  set_target_properties(ajar_test_plugin_${kind} PROPERTIES CXX_VISIBILITY_PRESET hidden)
  ajar_set_warnings(ajar_test_plugin_${kind})
endforeach()
set(AJAR_TEST_PLUGINS ${AJAR_TEST_PLUGINS} PARENT_SCOPE)  # tests/sim/ passes their paths
