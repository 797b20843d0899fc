# The Python package `ajar` (README.md, "ajar from Python"): the extension module ajar._ajar
# (pybind11) on the same libraries as the `ajar` program, and the package's Python files. The build
# tree's package is build/python/ajar: PYTHONPATH=build/python. Built for Debian's interpreter,
# /usr/bin/python3 (python3-numpy is its package; a python3 earlier on PATH, pyenv's say, may lack
# it), unless -DPython_EXECUTABLE says otherwise.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "The Python package needs python3-dev, pybind11-dev and python3-pybind11 "
                      "(scripts/install-deps.sh installs them); -DAJAR_BUILD_PYTHON=OFF builds "
                      "ajar without it")
endif()

set(AJAR_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/ajar)
pybind11_add_module(ajar_python_module MODULE src/module.cpp src/py_controller.cpp)
set_target_properties(ajar_python_module PROPERTIES
  OUTPUT_NAME _ajar
  LIBRARY_OUTPUT_DIRECTORY ${AJAR_PYTHON_PACKAGE_DIR})
# bench/'s sweep library: `ajar run --json`'s object, the suite runner, the summary (one source
# with the program).
target_link_libraries(ajar_python_module PRIVATE ajar_sweep ajar::sim)
ajar_set_warnings(ajar_python_module)

# The package's Python files beside the module, copied at build time.
set(ajar_python_sources ajar/__init__.py ajar/_gym.py)
set(ajar_python_copies "")
foreach(source IN LISTS ajar_python_sources)
  add_custom_command(
    OUTPUT ${CMAKE_BINARY_DIR}/python/${source}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${source}
            ${CMAKE_BINARY_DIR}/python/${source}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
  list(APPEND ajar_python_copies ${CMAKE_BINARY_DIR}/python/${source})
endforeach()
add_custom_target(ajar_python ALL DEPENDS ${ajar_python_copies} ajar_python_module)

# `cmake --install`: PREFIX/<AJAR_PYTHON_INSTALL_DIR>/ajar.
set(AJAR_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `cmake --install` puts the Python package, relative to the prefix")
file(RELATIVE_PATH ajar_python_to_libdir
     "${CMAKE_INSTALL_PREFIX}/${AJAR_PYTHON_INSTALL_DIR}/ajar"
     "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
# Installed, the module finds libajar_data.so in the install's library folder.
set_target_properties(ajar_python_module PROPERTIES INSTALL_RPATH "$ORIGIN/${ajar_python_to_libdir}")
install(TARGETS ajar_python_module LIBRARY DESTINATION ${AJAR_PYTHON_INSTALL_DIR}/ajar)
install(FILES ${ajar_python_sources} DESTINATION ${AJAR_PYTHON_INSTALL_DIR}/ajar)

if(AJAR_BUILD_TESTS)
  # The pytest tests (python/tests), run from the source tree's top (the tests open worlds/...).
  add_test(NAME python_package
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_package PROPERTIES
    LABELS python
    TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;AJAR_BUILD_DIR=${CMAKE_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
