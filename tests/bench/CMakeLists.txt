# bench/ tests: the pure parts of the user tools (the commands themselves, run as the real binary:
# tests/sim/cli_test.cpp).
ajar_add_test(cli_tools_tests
  SOURCES plot_quality_test.cpp tune_zone_test.cpp
  LIBS ajar_cli_tools
  LABELS unit)
