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

# The viewer bundle of `ajar replay` (sets AJAR_REPLAY_VIEWER_JS, its path in the build tree).
add_subdirectory(replay)

# The subcommands beyond `run` and `list`, a library so that their pure parts are unit-tested
# (tests/bench/).
add_library(ajar_cli_tools STATIC plot_quality.cpp plot_script.cpp
  plot_trace.cpp plot_deadband.cpp replay.cpp replay_trace.cpp replay_data.cpp robot_check.cpp)
target_include_directories(ajar_cli_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# plot_deadband replays the simulated sensors (ajar::physics's FaultySensors) to measure their noise.
target_link_libraries(ajar_cli_tools PUBLIC ajar::sim ajar::physics CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(ajar_cli_tools PRIVATE
  AJAR_DEFAULT_WORLD="${AJAR_DEFAULT_WORLD}"
  AJAR_DEFAULT_PARAMS="${PROJECT_SOURCE_DIR}/worlds/params/default.yaml"
  AJAR_REALISTIC_FAULTS="${PROJECT_SOURCE_DIR}/worlds/faults/realistic.yaml"
  AJAR_PLOT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/plot"
  AJAR_PYTHON="${AJAR_PYTHON}"
  AJAR_REPLAY_VIEWER_JS="${AJAR_REPLAY_VIEWER_JS}")
ajar_set_warnings(ajar_cli_tools)

add_executable(ajar ajar_main.cpp run_command.cpp)
target_link_libraries(ajar PRIVATE ajar_cli_tools ajar::sim CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(ajar PRIVATE
  AJAR_DEFAULT_WORLD="${AJAR_DEFAULT_WORLD}"
  AJAR_VERSION="${PROJECT_VERSION}")
ajar_set_warnings(ajar)
# `ajar replay` needs the bundle; with node and npm missing it still builds (and says so when run).
if(AJAR_REPLAY_VIEWER_AVAILABLE)
  add_dependencies(ajar ajar_replay_viewer)
endif()

# `ajar bench` and `ajar summary` (bench_command.h), a library so that tests/bench/ reaches their
# parts. The JSON lines name the commit HEAD was at when CMake last ran; CMake runs again after
# every commit or checkout (.git/logs/HEAD changes), so the name stays current.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE ajar_git_commit OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE ajar_git_result ERROR_QUIET)
if(NOT ajar_git_result EQUAL 0 OR ajar_git_commit STREQUAL "")
  set(ajar_git_commit unknown)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/.git/logs/HEAD)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/.git/logs/HEAD)
endif()
find_package(Threads REQUIRED)
add_library(ajar_sweep STATIC
  suite.cpp suite_inputs.cpp suite_runner.cpp episode_process.cpp sweep_output.cpp summary.cpp
  progress.cpp bench_command.cpp result_json.cpp
  plot_sweep.cpp tune_zone.cpp)
target_include_directories(ajar_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ajar_sweep
  PUBLIC ajar::sim ajar_cli_tools CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE yaml-cpp)
target_compile_definitions(ajar_sweep PRIVATE
  AJAR_DEFAULT_SUITE="${CMAKE_CURRENT_SOURCE_DIR}/suites/default.yaml"
  AJAR_TUNE_ZONE_SUITE="${CMAKE_CURRENT_SOURCE_DIR}/suites/tune_zone.yaml"
  AJAR_VERSION="${PROJECT_VERSION}")
# Only this file sees the commit: a new one recompiles it alone.
set_source_files_properties(suite_runner.cpp PROPERTIES COMPILE_DEFINITIONS AJAR_GIT_COMMIT="${ajar_git_commit}")
ajar_set_warnings(ajar_sweep)
target_link_libraries(ajar PRIVATE ajar_sweep)

if(AJAR_BUILD_BENCHMARKS)
  add_executable(ajar_benchmarks micro_benchmarks.cpp)
  # The raw Bullet step is one of the figures: ajar::physics directly.
  target_link_libraries(ajar_benchmarks PRIVATE ajar::sim ajar::physics benchmark::benchmark)
  target_compile_definitions(ajar_benchmarks PRIVATE AJAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  ajar_set_warnings(ajar_benchmarks)
  # The raw step in MuJoCo, a peer column of bench/perf_table.py, where libmujoco-dev is installed
  # (never required). Its header and library directly: Debian's CMake package names an include
  # directory of libqhull-dev, which it does not depend on.
  find_path(AJAR_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  find_library(AJAR_MUJOCO_LIBRARY mujoco)
  if(AJAR_MUJOCO_INCLUDE_DIR AND AJAR_MUJOCO_LIBRARY)
    message(STATUS "ajar: MuJoCo found (${AJAR_MUJOCO_LIBRARY}): BM_RawMujocoArmAndDoorStep is built")
    add_library(ajar_mujoco_reference STATIC mujoco_reference.cpp)
    target_include_directories(ajar_mujoco_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                               PRIVATE ${AJAR_MUJOCO_INCLUDE_DIR})
    target_link_libraries(ajar_mujoco_reference PUBLIC ajar::config PRIVATE ${AJAR_MUJOCO_LIBRARY})
    ajar_set_warnings(ajar_mujoco_reference)
    target_link_libraries(ajar_benchmarks PRIVATE ajar_mujoco_reference)
    target_compile_definitions(ajar_benchmarks PRIVATE AJAR_HAVE_MUJOCO)
  else()
    message(STATUS "ajar: no MuJoCo (libmujoco-dev): the MuJoCo peer of the raw step is not built")
  endif()
endif()
