# The viewer of `ajar replay` (bench/replay.h): viewer.js and three.js bundled by esbuild into one
# IIFE, ajar_replay_viewer.js in this folder of the build tree, which `ajar replay` reads at run
# time (AJAR_REPLAY_VIEWER_JS) and puts inline in the HTML. The npm packages are the exact versions
# of package-lock.json, installed by `npm ci` into the build tree (the source tree stays clean);
# npm ci runs again only when package.json or package-lock.json changed. playwright-core is there
# for the end-to-end test (tests/replay/).
#
# Without node and npm at configure time the rest of ajar still builds: the target
# ajar_replay_viewer then fails with a message saying what to install, and `ajar replay` says the
# bundle is missing.
# Internal cache entries: bench/ and tests/ (sibling folders) read them.
set(AJAR_REPLAY_VIEWER_JS "${CMAKE_CURRENT_BINARY_DIR}/ajar_replay_viewer.js" CACHE INTERNAL
    "The replay viewer bundle")
set(AJAR_REPLAY_NODE_MODULES "${CMAKE_CURRENT_BINARY_DIR}/node_modules" CACHE INTERNAL
    "The replay viewer's npm packages")

find_program(AJAR_NODE node DOC "Node.js, for bundling the replay viewer and its test")
find_program(AJAR_NPM npm DOC "npm, for installing the replay viewer's packages")

if(NOT AJAR_NODE OR NOT AJAR_NPM)
  message(WARNING "node or npm not found: `ajar replay` will lack its viewer (run "
                  "scripts/install-deps.sh, then configure again); everything else builds")
  add_custom_target(ajar_replay_viewer
    COMMAND ${CMAKE_COMMAND} -E echo
            "ajar_replay_viewer: node or npm was not found when CMake configured this build; install them (scripts/install-deps.sh) and configure again"
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
  set(AJAR_REPLAY_VIEWER_AVAILABLE OFF CACHE INTERNAL "node and npm found")
  return()
endif()
set(AJAR_REPLAY_VIEWER_AVAILABLE ON CACHE INTERNAL "node and npm found")

set(stage "${CMAKE_CURRENT_BINARY_DIR}")
configure_file(package.json "${stage}/package.json" COPYONLY)
configure_file(package-lock.json "${stage}/package-lock.json" COPYONLY)
set(npm_stamp "${stage}/npm-ci.stamp")
add_custom_command(
  OUTPUT "${npm_stamp}"
  COMMAND "${AJAR_NPM}" ci --no-audit --no-fund --loglevel=error
  COMMAND "${CMAKE_COMMAND}" -E touch "${npm_stamp}"
  DEPENDS "${stage}/package.json" "${stage}/package-lock.json"
  WORKING_DIRECTORY "${stage}"
  COMMENT "npm ci: three, esbuild, playwright-core (bench/replay/package-lock.json)"
  VERBATIM)
# esbuild resolves the bare imports ('three') of viewer.js, which stays in the source tree, from
# the build tree's node_modules through NODE_PATH. .bin/esbuild is the native binary once the
# package's install script ran, a node launcher of it where npm skips install scripts: either runs.
add_custom_command(
  OUTPUT "${stage}/ajar_replay_viewer.js"
  COMMAND "${CMAKE_COMMAND}" -E env "NODE_PATH=${stage}/node_modules"
          "${stage}/node_modules/.bin/esbuild"
          "${CMAKE_CURRENT_SOURCE_DIR}/viewer.js" --bundle --format=iife --minify
          --target=es2020 --legal-comments=inline --log-level=warning
          "--outfile=${stage}/ajar_replay_viewer.js"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/viewer.js" "${npm_stamp}"
  COMMENT "esbuild: the replay viewer (bench/replay/viewer.js + three.js) into one script"
  VERBATIM)
add_custom_target(ajar_replay_viewer ALL DEPENDS "${stage}/ajar_replay_viewer.js")
