# ajar::config's tests: the world, parameter and faults files, the reader's fuzzing, the data dir.
ajar_add_test(config_tests
  SOURCES world_file_test.cpp parser_fuzz_test.cpp data_dir_test.cpp
  LIBS ajar::config ajar_test_support
  LABELS unit)
