# Schemas are compiled in, so validation never depends on where the program is run from.
file(GLOB MORPHODEV_SCHEMA_FILES CONFIGURE_DEPENDS "${MORPHODEV_SCHEMA_DIR}/*.json")
set(MORPHODEV_EMBEDDED_SCHEMAS "${CMAKE_CURRENT_BINARY_DIR}/embedded_schemas.cpp")
add_custom_command(
  OUTPUT "${MORPHODEV_EMBEDDED_SCHEMAS}"
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${MORPHODEV_EMBEDDED_SCHEMAS}
          -DSCHEMA_DIR=${MORPHODEV_SCHEMA_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/embed_schemas.cmake
  DEPENDS ${MORPHODEV_SCHEMA_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_schemas.cmake
  COMMENT "Embedding JSON schemas")

# The engine: NEAT, robot model, experiments, plugin loading, I/O.
file(GLOB_RECURSE MORPHODEV_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(morphodev_core STATIC ${MORPHODEV_CORE_SOURCES} ${MORPHODEV_EMBEDDED_SCHEMAS})
add_library(morphodev::core ALIAS morphodev_core)
set_target_properties(morphodev_core PROPERTIES EXPORT_NAME core)
# The core's own API; not part of the SDK, installed apart from it (component `core`).
target_include_directories(morphodev_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/morphodev-core>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(morphodev_core
  PUBLIC morphodev::sdk
  PRIVATE Boost::filesystem valijson TBB::tbb ${CMAKE_DL_LIBS})
target_compile_options(morphodev_core PRIVATE ${MORPHODEV_WARNINGS})
# A sanitized core needs the sanitizer's runtime in every program that links it, installed too.
if(MORPHODEV_ACTIVE_SANITIZERS)
  target_link_options(morphodev_core INTERFACE -fsanitize=${MORPHODEV_ACTIVE_SANITIZERS})
endif()
target_compile_definitions(morphodev_core PRIVATE
  MORPHODEV_BUILD_PLUGIN_DIR="${MORPHODEV_BUILD_PLUGIN_DIR}"
  MORPHODEV_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${MORPHODEV_PLUGIN_INSTALL_DIR}"
  MORPHODEV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The command-line program: one main, one file per subcommand.
file(GLOB MORPHODEV_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(morphodev ${MORPHODEV_CLI_SOURCES})
target_link_libraries(morphodev PRIVATE morphodev::core CLI11::CLI11 TBB::tbb)
target_compile_options(morphodev PRIVATE ${MORPHODEV_WARNINGS})
target_compile_definitions(morphodev PRIVATE MORPHODEV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(morphodev PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
if(MORPHODEV_WITH_MPI)
  target_link_libraries(morphodev PRIVATE MPI::MPI_CXX)
  target_compile_definitions(morphodev PRIVATE MORPHODEV_HAVE_MPI=1)
endif()
