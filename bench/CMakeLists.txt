# The ajar command-line program and the micro-benchmarks. No physics and no control law here.
add_executable(ajar ajar_main.cpp result_json.cpp trace_writer.cpp)
target_link_libraries(ajar PRIVATE ajar::sim CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(ajar PRIVATE
  AJAR_DEFAULT_WORLD="${PROJECT_SOURCE_DIR}/worlds/kitchen.yaml"
  AJAR_VERSION="${PROJECT_VERSION}")
ajar_set_warnings(ajar)

if(AJAR_BUILD_BENCHMARKS)
  add_executable(ajar_benchmarks micro_benchmarks.cpp)
  target_link_libraries(ajar_benchmarks PRIVATE ajar::sim benchmark::benchmark)
  target_compile_definitions(ajar_benchmarks PRIVATE AJAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  ajar_set_warnings(ajar_benchmarks)
endif()
