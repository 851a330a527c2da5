# The study's learner itself (MultiNEAT) driving morphodev's evaluation; see README.md.
#
#   cmake -S tools/multineat_learner -B build-multineat -DCMAKE_BUILD_TYPE=Release \
#         -DCMAKE_PREFIX_PATH=<morphodev prefix> -DMULTINEAT_SOURCE_DIR=<MultiNEAT checkout>/src
#   cmake --build build-multineat
cmake_minimum_required(VERSION 3.21)
project(morphodev_multineat_learner LANGUAGES CXX)

set(MULTINEAT_SOURCE_DIR "" CACHE PATH "src/ of a MultiNEAT checkout (commit 19b4262)")
if(NOT EXISTS "${MULTINEAT_SOURCE_DIR}/Population.cpp")
  message(FATAL_ERROR "MULTINEAT_SOURCE_DIR: no Population.cpp in '${MULTINEAT_SOURCE_DIR}'")
endif()
find_package(morphodev 0.1 REQUIRED COMPONENTS core)
find_package(Boost REQUIRED)

set(CMAKE_CXX_STANDARD 17)
add_library(multineat STATIC
  ${MULTINEAT_SOURCE_DIR}/Genome.cpp ${MULTINEAT_SOURCE_DIR}/Innovation.cpp
  ${MULTINEAT_SOURCE_DIR}/NeuralNetwork.cpp ${MULTINEAT_SOURCE_DIR}/Parameters.cpp
  ${MULTINEAT_SOURCE_DIR}/PhenotypeBehavior.cpp ${MULTINEAT_SOURCE_DIR}/Population.cpp
  ${MULTINEAT_SOURCE_DIR}/Random.cpp ${MULTINEAT_SOURCE_DIR}/Species.cpp
  ${MULTINEAT_SOURCE_DIR}/Substrate.cpp ${MULTINEAT_SOURCE_DIR}/Traits.cpp
  ${MULTINEAT_SOURCE_DIR}/Utils.cpp)
target_include_directories(multineat PUBLIC ${MULTINEAT_SOURCE_DIR})
target_compile_definitions(multineat PUBLIC USE_BOOST_RANDOM)
target_compile_options(multineat PRIVATE -w)
target_link_libraries(multineat PUBLIC Boost::boost)

add_executable(multineat_learner multineat_learner.cpp)
target_link_libraries(multineat_learner PRIVATE multineat morphodev::core)

add_executable(multineat_check_networks multineat_check_networks.cpp)
target_link_libraries(multineat_check_networks PRIVATE multineat morphodev::core)
