# `ajar replay` end to end in headless Chromium (Debian's chromium, driven by playwright-core from
# the build tree's node_modules: bench/replay/CMakeLists.txt). The screenshots stay in
# test-artefacts/replay/ of the build tree.
set(AJAR_CHROMIUM /usr/bin/chromium CACHE FILEPATH "The Chromium the replay test drives")
if(AJAR_REPLAY_VIEWER_AVAILABLE)
  add_test(NAME ReplayE2eTest.DoorEpisodeInHeadlessChromium
           COMMAND "${AJAR_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/replay_e2e.test.mjs")
  set_tests_properties(ReplayE2eTest.DoorEpisodeInHeadlessChromium PROPERTIES
    LABELS e2e
    TIMEOUT 90
    # It times the page's start (the bar is 2 s): alone, so that the other tests' episodes do not
    # take the cores from Chromium while it measures.
    RUN_SERIAL ON
    ENVIRONMENT "TMPDIR=${AJAR_TEST_TMPDIR};AJAR_BINARY=$<TARGET_FILE:ajar>;AJAR_SOURCE_DIR=${PROJECT_SOURCE_DIR};AJAR_REPLAY_NODE_MODULES=${AJAR_REPLAY_NODE_MODULES};AJAR_CHROMIUM=${AJAR_CHROMIUM};AJAR_TEST_ARTEFACTS=${CMAKE_BINARY_DIR}/test-artefacts/replay")
else()
  # Said, not skipped: a build without node cannot show that the replay works.
  add_test(NAME ReplayE2eTest.DoorEpisodeInHeadlessChromium
           COMMAND "${CMAKE_COMMAND}" -E echo
                   "node or npm was not found when CMake configured this build: install them (scripts/install-deps.sh) and configure again")
  set_tests_properties(ReplayE2eTest.DoorEpisodeInHeadlessChromium PROPERTIES LABELS e2e WILL_FAIL ON)
endif()
