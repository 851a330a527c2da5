# morphodev_add_plugin(<target> SOURCES <src>... [LIBRARIES <lib>...])
#
# Builds a morphodev plugin as a loadable module that links only the SDK (morphodev::sdk).
# In the morphodev tree it lands in the build's plugin folder, found without configuration;
# out of tree it lands in the caller's build folder (add that folder to MORPHODEV_PLUGIN_PATH).
# Installed plugins go to <libdir>/morphodev/plugins, which the installed morphodev searches.
function(morphodev_add_plugin target)
  cmake_parse_arguments(ARG "NO_INSTALL" "" "SOURCES;LIBRARIES" ${ARGN})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE morphodev::sdk ${ARG_LIBRARIES})
  set_target_properties(${target} PROPERTIES CXX_VISIBILITY_PRESET hidden
                                             VISIBILITY_INLINES_HIDDEN ON)
  if(DEFINED MORPHODEV_BUILD_PLUGIN_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                                               "${MORPHODEV_BUILD_PLUGIN_DIR}")
  endif()
  if(DEFINED MORPHODEV_WARNINGS)
    target_compile_options(${target} PRIVATE ${MORPHODEV_WARNINGS})
  endif()
  set_property(GLOBAL APPEND PROPERTY MORPHODEV_PLUGIN_TARGETS ${target})
  if(NOT ARG_NO_INSTALL)
    if(NOT DEFINED MORPHODEV_PLUGIN_INSTALL_DIR)
      set(MORPHODEV_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/morphodev/plugins")
    endif()
    install(TARGETS ${target} LIBRARY DESTINATION "${MORPHODEV_PLUGIN_INSTALL_DIR}")
  endif()
endfunction()
