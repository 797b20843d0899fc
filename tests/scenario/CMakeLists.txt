# ajar::scenario's tests: the random mechanisms (unit), and episodes on them (e2e).
ajar_add_test(scenario_tests
  SOURCES random_mechanism_test.cpp
  LIBS ajar::scenario
  LABELS unit)
ajar_add_test(scenario_e2e_tests
  SOURCES random_mechanism_e2e_test.cpp
  LIBS ajar::scenario ajar::sim
  LABELS e2e)
