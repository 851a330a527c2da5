# Test areas, one folder each; plugin tests live beside their plugins.
file(GLOB MORPHODEV_TEST_AREAS LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(area ${MORPHODEV_TEST_AREAS})
  if(IS_DIRECTORY "${area}" AND EXISTS "${area}/CMakeLists.txt")
    add_subdirectory("${area}")
  endif()
endforeach()
