# ajar's dependency rule, written once (README.md, "Architecture", says it in words): the layers
# from the bottom up; each may link only the layers before it in this list. The targets' include
# folders are their own, so an include from a layer a target does not link fails to compile.
# ajar_check_layers() (run at the end of configuring) fails the configuration when a layer links
# one above it (CMake accepts cycles among static libraries: this is what stops them) or a
# third-party library that belongs to another layer alone.
set(AJAR_LAYERS controller geometry robot config scenario physics sim)
# Targets that belong to a layer without being it: the data folder's lookup is the config layer's.
set(AJAR_LAYER_OF_data config)
# Third-party libraries that only one layer may link: the simulator's physics, the robot's
# geometry (URDF, collision, planning), the files' reader.
set(AJAR_ONLY_LAYER_OF_ajar_dep::bullet physics)
set(AJAR_ONLY_LAYER_OF_fcl geometry)
set(AJAR_ONLY_LAYER_OF_ajar_dep::ompl geometry)
set(AJAR_ONLY_LAYER_OF_ajar_dep::urdfdom geometry)
set(AJAR_ONLY_LAYER_OF_ajar_dep::tinyxml geometry)
set(AJAR_ONLY_LAYER_OF_assimp::assimp geometry)
set(AJAR_ONLY_LAYER_OF_yaml-cpp config)

# ajar_add_layer(<layer> SOURCES <files...> [PUBLIC <targets...>] [PRIVATE <targets...>])
# The static library ajar_<layer> of one of AJAR_LAYERS, its alias ajar::<layer> (the installed
# package's name too), its own include folder (<folder>/include, installed as include/), warnings on.
function(ajar_add_layer layer)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(NOT layer IN_LIST AJAR_LAYERS)
    message(FATAL_ERROR "ajar_add_layer(${layer}): not one of the layers (${AJAR_LAYERS})")
  endif()
  add_library(ajar_${layer} ${ARG_SOURCES})
  add_library(ajar::${layer} ALIAS ajar_${layer})
  set_target_properties(ajar_${layer} PROPERTIES EXPORT_NAME ${layer})
  target_include_directories(ajar_${layer} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(ajar_${layer} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  ajar_set_warnings(ajar_${layer})
endfunction()

# The layer index of an ajar target or alias (ajar_robot, ajar::robot), or -1.
function(_ajar_layer_index name out)
  set(index -1)
  if(name MATCHES "^(ajar::|ajar_)([a-z]+)$")
    set(layer ${CMAKE_MATCH_2})
    if(DEFINED AJAR_LAYER_OF_${layer})
      set(layer ${AJAR_LAYER_OF_${layer}})
    endif()
    list(FIND AJAR_LAYERS ${layer} index)
  endif()
  set(${out} ${index} PARENT_SCOPE)
endfunction()

function(ajar_check_layers)
  foreach(layer IN LISTS AJAR_LAYERS)
    if(NOT TARGET ajar_${layer})
      continue()
    endif()
    list(FIND AJAR_LAYERS ${layer} own)
    foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
      get_target_property(links ajar_${layer} ${property})
      if(NOT links)
        continue()
      endif()
      foreach(link IN LISTS links)
        string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" link "${link}")
        _ajar_layer_index("${link}" other)
        if(other GREATER own)
          message(FATAL_ERROR "ajar's layers (cmake/AjarLayers.cmake): ajar_${layer} links "
                              "${link}, which is not below it (the order, bottom first: "
                              "${AJAR_LAYERS})")
        endif()
        if(DEFINED AJAR_ONLY_LAYER_OF_${link} AND NOT AJAR_ONLY_LAYER_OF_${link} STREQUAL layer)
          message(FATAL_ERROR "ajar's layers (cmake/AjarLayers.cmake): ajar_${layer} links "
                              "${link}, which only ajar_${AJAR_ONLY_LAYER_OF_${link}} may link")
        endif()
      endforeach()
    endforeach()
  endforeach()
endfunction()
