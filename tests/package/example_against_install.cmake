# The package test (tests/package/CMakeLists.txt): install this build into a fresh prefix, build
# examples/pull_controller against the installed package alone, and run its tests and its plugin.
#   cmake -DAJAR_BUILD_DIR=... -DAJAR_SOURCE_DIR=... -DAJAR_PROGRAM=... -P example_against_install.cmake
foreach(var AJAR_BUILD_DIR AJAR_SOURCE_DIR AJAR_PROGRAM)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "example_against_install.cmake: -D${var}=... missing")
  endif()
endforeach()
set(prefix "${AJAR_BUILD_DIR}/test-install")
set(example "${AJAR_BUILD_DIR}/test-example")

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "package test: ${what} failed (${code}): ${ARGN}")
  endif()
endfunction()

file(REMOVE_RECURSE "${prefix}" "${example}")
run_step("install" ${CMAKE_COMMAND} --install "${AJAR_BUILD_DIR}" --prefix "${prefix}")
# Only the install prefix: nothing of the source or build tree is on the example's paths.
run_step("configure the example" ${CMAKE_COMMAND} -S "${AJAR_SOURCE_DIR}/examples/pull_controller"
         -B "${example}" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}")
run_step("build the example" ${CMAKE_COMMAND} --build "${example}" -j2)
run_step("the example's tests" ${CMAKE_COMMAND} -E env --unset=AJAR_DATA_DIR
         ${CMAKE_CTEST_COMMAND} --test-dir "${example}" --output-on-failure)
# Its controller as a plugin of this build's ajar: it opens the drawer.
execute_process(COMMAND "${AJAR_PROGRAM}" run --world "${prefix}/share/ajar/kitchen.yaml"
                        --mechanism drawer --json
                        --controller-plugin "${example}/libpull_controller_plugin.so"
                OUTPUT_VARIABLE result RESULT_VARIABLE code)
if(NOT code EQUAL 0 OR NOT result MATCHES "\"controller\":\"pull\"" OR NOT result MATCHES "\"reason\":\"target-reached\"")
  message(FATAL_ERROR "package test: ajar run --controller-plugin (exit ${code}): ${result}")
endif()
message(STATUS "package test: the example built against ${prefix} passed its tests; its plugin opened the drawer")
