# ajar::scenario's tests: the random mechanisms and their ranges file (unit; the README's tables
# against the shipped file), and episodes on them (e2e).
ajar_add_test(scenario_tests
  SOURCES random_mechanism_test.cpp random_mechanism_ranges_test.cpp ranges_readme_test.cpp
  LIBS ajar::scenario
  LABELS unit)
ajar_add_test(scenario_e2e_tests
  SOURCES random_mechanism_e2e_test.cpp
  LIBS ajar::scenario ajar::sim
  LABELS e2e)
