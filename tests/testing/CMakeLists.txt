# ajar::testing, the task-test helper (testing/).
ajar_add_test(task_test_tests
  SOURCES task_test_test.cpp
  LIBS ajar::testing
  LABELS e2e)
