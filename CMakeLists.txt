cmake_minimum_required(VERSION 3.22)
project(randcuts VERSION 0.1.0 DESCRIPTION "Randomized cuts for 3D mesh analysis" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(RANDCUTS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RANDCUTS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(RANDCUTS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# All dependencies are Debian 12 packages (see README, "Dependencies").
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O2)
endif()
if(RANDCUTS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Git revision for run metadata, refreshed at every build (written only when it changes).
set(RANDCUTS_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(randcuts_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${RANDCUTS_GENERATED_DIR}/randcuts_revision.h
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/write_revision.cmake
  BYPRODUCTS ${RANDCUTS_GENERATED_DIR}/randcuts_revision.h
  COMMENT "Recording git revision")

add_subdirectory(algorithms)
add_subdirectory(baselines)
add_subdirectory(datasets)
add_subdirectory(harness)

if(RANDCUTS_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
