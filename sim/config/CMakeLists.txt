# ajar::config: the files a user writes (world, parameter and suite files; worlds/README.md) as
# plain structs, read by one checked YAML reader (yaml_reader.h) and validated once, where they
# are read. yaml-cpp is in yaml_reader.h's interface: the scenario's and the suite's readers build
# on it.
ajar_add_layer(config
  SOURCES
    src/yaml_reader.cpp
    src/world_file.cpp
    src/robot_reader.cpp
    src/mechanism_reader.cpp
    src/params_file.cpp
  PUBLIC ajar::robot ajar::geometry ajar::controller yaml-cpp ajar::data)

# ajar::data: where the shipped data is (data_dir.h). A shared library, the only one: it finds the
# installation it belongs to from its own path (<libdir>/../share/ajar), which a static library
# linked into a user's program cannot; in a build tree it falls back to the source tree's worlds/.
file(RELATIVE_PATH ajar_data_from_libdir "${CMAKE_INSTALL_FULL_LIBDIR}"
     "${CMAKE_INSTALL_FULL_DATADIR}/ajar")
add_library(ajar_data SHARED src/data_dir.cpp)
add_library(ajar::data ALIAS ajar_data)
set_target_properties(ajar_data PROPERTIES EXPORT_NAME data VERSION ${PROJECT_VERSION}
                                           SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(ajar_data PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(ajar_data PRIVATE
  AJAR_DATA_DIR_FROM_LIBDIR="${ajar_data_from_libdir}"
  AJAR_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/worlds")
target_link_libraries(ajar_data PUBLIC ajar::controller PRIVATE ${CMAKE_DL_LIBS})
ajar_set_warnings(ajar_data)
