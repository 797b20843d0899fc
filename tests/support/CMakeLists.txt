# Test support: the allocation counter (an OBJECT library, so its malloc interposer is always linked).
add_library(ajar_test_support OBJECT allocation_counter.cpp)
target_include_directories(ajar_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ajar_test_support PUBLIC Eigen3::Eigen)
target_compile_definitions(ajar_test_support PUBLIC EIGEN_RUNTIME_NO_MALLOC)
ajar_set_warnings(ajar_test_support)

ajar_add_test(test_support_tests SOURCES allocation_counter_test.cpp LIBS ajar_test_support LABELS unit)
