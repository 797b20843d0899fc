# bench/ tests: the pure parts of the user tools (the commands themselves, run as the real binary:
# tests/sim/cli_test.cpp).
ajar_add_test(cli_tools_tests
  SOURCES plot_quality_test.cpp replay_test.cpp
  LIBS ajar_cli_tools
  LABELS unit)
# replay_test.cpp measures the HTML with the real viewer bundle (and says so when it is missing).
if(AJAR_REPLAY_VIEWER_AVAILABLE)
  add_dependencies(cli_tools_tests ajar_replay_viewer)
endif()
# `ajar bench` and `ajar summary`: the suite reader and the summary (no episode runs), the sweeps
# (four short episodes each), and the commands run as the real binary.
ajar_add_test(sweep_tests
  SOURCES suite_test.cpp summary_test.cpp plot_sweep_test.cpp suite_inputs_test.cpp
          episode_process_test.cpp input_fuzz_test.cpp tune_zone_test.cpp
  LIBS ajar_sweep ajar_test_support
  LABELS unit)
ajar_add_test(sweep_e2e_tests
  SOURCES suite_runner_test.cpp bench_command_test.cpp
  LIBS ajar_sweep ajar_test_support
  LABELS e2e)
target_compile_definitions(sweep_e2e_tests PRIVATE AJAR_BINARY="$<TARGET_FILE:ajar>")
add_dependencies(sweep_e2e_tests ajar)
foreach(kind hold nan wrong_abi no_entry_point segv_update throwing_update)  # tests/plugins/
  string(TOUPPER ${kind} KIND)
  target_compile_definitions(sweep_e2e_tests PRIVATE
    AJAR_TEST_PLUGIN_${KIND}="$<TARGET_FILE:ajar_test_plugin_${kind}>")
  add_dependencies(sweep_e2e_tests ajar_test_plugin_${kind})
endforeach()

# A real Slurm run (scripts/slurm_single_node.sh): a single-node cluster on loopback, a job array
# of `ajar bench --shard` submitted with sbatch, the shards' summary against the unsharded run's.
# Label `slurm`; skipped (exit 77, said why) where it cannot run: not root, no slurm-wlm, or no
# slurmd coming up.
add_test(NAME slurm_job_array_of_shards
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm_single_node.sh $<TARGET_FILE:ajar>
                 ${CMAKE_CURRENT_SOURCE_DIR}/slurm_suite.yaml ${AJAR_TEST_TMPDIR}/slurm 4)
set_tests_properties(slurm_job_array_of_shards PROPERTIES LABELS slurm SKIP_RETURN_CODE 77
                     TIMEOUT 300 RUN_SERIAL TRUE)
# The MuJoCo peer of the raw Bullet step, where libmujoco-dev is installed (bench/CMakeLists.txt).
if(TARGET ajar_mujoco_reference)
  ajar_add_test(mujoco_reference_tests
    SOURCES mujoco_reference_test.cpp
    LIBS ajar_mujoco_reference ajar::physics ajar::sim
    LABELS unit)
endif()
