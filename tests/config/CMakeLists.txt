# ajar::config's tests: the checked reader, the world, parameter and faults files, the reader's
# fuzzing, the data dir.
ajar_add_test(config_tests
  SOURCES yaml_reader_test.cpp world_file_test.cpp parser_fuzz_test.cpp data_dir_test.cpp
  LIBS ajar::config ajar_test_support
  LABELS unit)
