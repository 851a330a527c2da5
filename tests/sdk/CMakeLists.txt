# The SDK boundary: a plugin that includes a core header fails to compile, in this tree and
# against an installed morphodev; the SDK installs on its own and suffices for a plugin.

# In-tree plugins that include a core header; built only by the test, which expects failure.
foreach(case genome registry)
  add_library(fixture_sdk_includes_${case} MODULE EXCLUDE_FROM_ALL
              core_header_project/includes_${case}.cpp)
  target_link_libraries(fixture_sdk_includes_${case} PRIVATE morphodev::sdk)
endforeach()

set(sdk_test_args
  -DBUILD_DIR=${CMAKE_BINARY_DIR}
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
  -DGENERATOR=${CMAKE_GENERATOR}
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER})
add_test(NAME sdk_core_header_refused_in_tree
  COMMAND ${CMAKE_COMMAND} ${sdk_test_args} -DCASE=in_tree
          -P ${CMAKE_CURRENT_SOURCE_DIR}/sdk_boundary_test.cmake)
add_test(NAME sdk_installed_alone
  COMMAND ${CMAKE_COMMAND} ${sdk_test_args} -DCASE=installed
          -P ${CMAKE_CURRENT_SOURCE_DIR}/sdk_boundary_test.cmake)
set_tests_properties(sdk_core_header_refused_in_tree sdk_installed_alone PROPERTIES
  TIMEOUT 600 LABELS "install")
# The in-tree case runs the build tool in this build folder.
set_tests_properties(sdk_core_header_refused_in_tree PROPERTIES RESOURCE_LOCK morphodev_build_dir)

# Plugins link only the SDK: the link closure of every plugin target (and of a fixture that
# links the core, which the check must catch) and the morphodev symbols of the built libraries.
add_library(fixture_links_core MODULE links_core/links_core.cpp)
target_link_libraries(fixture_links_core PRIVATE morphodev::sdk morphodev::core)
set_target_properties(fixture_links_core PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                    VISIBILITY_INLINES_HIDDEN ON)

# The targets `target` links, through every linked target's INTERFACE_LINK_LIBRARIES.
function(morphodev_link_closure target out)
  set(seen "")
  set(queue "")
  get_target_property(direct ${target} LINK_LIBRARIES)
  if(direct)
    list(APPEND queue ${direct})
  endif()
  while(queue)
    list(POP_FRONT queue item)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
    if(NOT TARGET "${item}" OR item IN_LIST seen)
      continue()
    endif()
    get_target_property(aliased "${item}" ALIASED_TARGET)
    if(aliased)
      list(APPEND seen "${item}")
      set(item "${aliased}")
    endif()
    list(APPEND seen "${item}")
    get_target_property(next "${item}" INTERFACE_LINK_LIBRARIES)
    if(next)
      list(APPEND queue ${next})
    endif()
    get_target_property(type "${item}" TYPE)
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(more "${item}" LINK_LIBRARIES)
      if(more)
        list(APPEND queue ${more})
      endif()
    endif()
  endwhile()
  set(${out} "${seen}" PARENT_SCOPE)
endfunction()

get_property(plugin_targets GLOBAL PROPERTY MORPHODEV_PLUGIN_TARGETS)
set(closures "")
set(plugin_libraries "")
foreach(target ${plugin_targets} fixture_links_core)
  morphodev_link_closure(${target} closure)
  string(REPLACE ";" "," closure "${closure}")
  string(APPEND closures "${target}=${closure}\n")
  if(NOT target STREQUAL "fixture_links_core")
    list(APPEND plugin_libraries "${target}=$<TARGET_FILE:${target}>")
  endif()
endforeach()
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/plugin_link_closures.txt" "${closures}")
foreach(case pass fail)
  if(case STREQUAL "pass")
    set(libraries ${plugin_libraries})
    set(name sdk_plugins_link_only_sdk)
  else()
    set(libraries "fixture_links_core=$<TARGET_FILE:fixture_links_core>")
    set(name sdk_plugin_link_check_catches_core)
  endif()
  add_test(NAME ${name}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plugin_links_test.py ${CMAKE_NM}
            $<TARGET_FILE:morphodev_core> ${CMAKE_CURRENT_BINARY_DIR}/plugin_link_closures.txt
            ${case} ${libraries})
endforeach()
