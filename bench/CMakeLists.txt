# The ajar command-line program and the micro-benchmarks. No physics and no control law here.
set(AJAR_DEFAULT_WORLD "${PROJECT_SOURCE_DIR}/worlds/kitchen.yaml")
# The interpreter that draws the figures of `ajar plot quality` and `ajar tune-zone`: Debian's own,
# the one python3-matplotlib installs for (a python3 earlier on PATH, pyenv's say, may lack it).
if(EXISTS /usr/bin/python3)
  set(ajar_python_default /usr/bin/python3)
else()
  set(ajar_python_default python3)
endif()
set(AJAR_PYTHON "${ajar_python_default}" CACHE STRING
    "Python interpreter with matplotlib for ajar's figures (the environment's AJAR_PYTHON overrides it)")

# The subcommands beyond `run` and `list`, a library so that their pure parts are unit-tested
# (tests/bench/).
add_library(ajar_cli_tools STATIC plot_quality.cpp plot_script.cpp tune_zone.cpp)
target_include_directories(ajar_cli_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ajar_cli_tools PUBLIC ajar::sim CLI11::CLI11)
target_compile_definitions(ajar_cli_tools PRIVATE
  AJAR_DEFAULT_WORLD="${AJAR_DEFAULT_WORLD}"
  AJAR_MOBILE_WORLD="${PROJECT_SOURCE_DIR}/worlds/mobile.yaml"
  AJAR_PLOT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/plot"
  AJAR_PYTHON="${AJAR_PYTHON}")
ajar_set_warnings(ajar_cli_tools)

add_executable(ajar ajar_main.cpp result_json.cpp trace_writer.cpp)
target_link_libraries(ajar PRIVATE ajar_cli_tools ajar::sim CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(ajar PRIVATE
  AJAR_DEFAULT_WORLD="${AJAR_DEFAULT_WORLD}"
  AJAR_VERSION="${PROJECT_VERSION}")
ajar_set_warnings(ajar)

if(AJAR_BUILD_BENCHMARKS)
  add_executable(ajar_benchmarks micro_benchmarks.cpp)
  target_link_libraries(ajar_benchmarks PRIVATE ajar::sim benchmark::benchmark)
  target_compile_definitions(ajar_benchmarks PRIVATE AJAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  ajar_set_warnings(ajar_benchmarks)
endif()
