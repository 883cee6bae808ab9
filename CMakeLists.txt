cmake_minimum_required(VERSION 3.22)
project(randcuts VERSION 0.2.0 DESCRIPTION "Randomized cuts for 3D mesh analysis" LANGUAGES CXX)

# Built on its own, or inside a parent project (add_subdirectory / FetchContent):
# tests and benchmarks are on only for the top-level build, and nothing here
# assumes CMAKE_SOURCE_DIR is this folder.
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(RANDCUTS_TOP_LEVEL ON)
else()
  set(RANDCUTS_TOP_LEVEL OFF)
endif()

if(RANDCUTS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(RANDCUTS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
endif()

option(RANDCUTS_BUILD_TESTS "Build the GoogleTest suite" ${RANDCUTS_TOP_LEVEL})
option(RANDCUTS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${RANDCUTS_TOP_LEVEL})
option(RANDCUTS_BUILD_CLI "Build the randcuts program" ON)
option(RANDCUTS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RANDCUTS_INSTALL "Generate install rules (program, libraries, headers, CMake package)" ON)
option(RANDCUTS_BUILD_VIEWER "Bundle the viewer page (viewer/, needs Node.js and npm ci)" ON)
# OFF: the quick start's core program (scripts/demo.sh): every command of the main
# job and the randomized-cuts methods, without the baselines, registration,
# deformation, the §6 experiments and the 2009 study, which are half of the
# compile time. Those methods and commands then say how to build them.
option(RANDCUTS_FULL_PROGRAM "Build the baselines, registration, deformation, experiments and study" ON)
if(NOT RANDCUTS_FULL_PROGRAM)
  foreach(part TESTS BENCHMARKS PYTHON)
    if(RANDCUTS_BUILD_${part})
      message(FATAL_ERROR "RANDCUTS_BUILD_${part} needs RANDCUTS_FULL_PROGRAM=ON (the core program is the quick start's build)")
    endif()
  endforeach()
endif()

include(GNUInstallDirs)

# All dependencies are Debian 12 packages (see README, "Dependencies").
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
if(RANDCUTS_BUILD_CLI)
  find_package(CLI11 REQUIRED)
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O2)
endif()
# Calls inside the shared library stay direct (no interposition through the PLT).
add_compile_options(-fno-semantic-interposition)
if(RANDCUTS_SANITIZE)
  # -fno-sanitize-recover: every UBSan report aborts the test (CI sets UBSAN_OPTIONS=halt_on_error=1 too).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the installed program finds its resources (embedded meshes, table scripts).
set(RANDCUTS_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/randcuts)
if(IS_ABSOLUTE "${CMAKE_INSTALL_DATADIR}")
  set(RANDCUTS_INSTALL_FULL_DATADIR ${CMAKE_INSTALL_DATADIR}/randcuts)
else()
  set(RANDCUTS_INSTALL_FULL_DATADIR ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/randcuts)
endif()

# Git revision for run metadata, refreshed at every build (written only when it changes).
set(RANDCUTS_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
add_custom_target(randcuts_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${RANDCUTS_GENERATED_DIR}/randcuts_revision.h
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/write_revision.cmake
  BYPRODUCTS ${RANDCUTS_GENERATED_DIR}/randcuts_revision.h
  COMMENT "Recording git revision")

# Each folder builds an OBJECT library; together they are one shared library,
# librandcuts.so (target randcuts_library, exported as randcuts::randcuts), so
# the program, plugins and the Python module share one copy of every type.
add_subdirectory(algorithms)
if(RANDCUTS_FULL_PROGRAM)
  add_subdirectory(baselines)
endif()
add_subdirectory(datasets)

add_library(randcuts_library SHARED)
add_library(randcuts::randcuts ALIAS randcuts_library)
set_target_properties(randcuts_library PROPERTIES OUTPUT_NAME randcuts EXPORT_NAME randcuts
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_link_libraries(randcuts_library
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE randcuts_algorithms randcuts_adapters randcuts_datasets ${CMAKE_DL_LIBS})
if(RANDCUTS_FULL_PROGRAM)
  target_link_libraries(randcuts_library PRIVATE randcuts_baselines)
endif()
configure_file(cmake/randcuts.h.in ${PROJECT_BINARY_DIR}/include/randcuts/randcuts.h @ONLY)
target_include_directories(randcuts_library PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/randcuts>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
if(RANDCUTS_SANITIZE)
  # A sanitized package: whatever links it must load the sanitizer runtimes first.
  target_link_options(randcuts_library INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
endif()

# The viewer page template (viewer/), filled by `randcuts view`.
set(RANDCUTS_VIEWER_TEMPLATE ${PROJECT_BINARY_DIR}/viewer/randcuts-viewer.html)
if(RANDCUTS_BUILD_CLI)
  add_subdirectory(viewer)
endif()

add_subdirectory(harness)

# The Python module `randcuts` (python/): on when pybind11 and the development
# files of Debian's /usr/bin/python3 are found.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development)
if(Python3_FOUND)
  find_package(pybind11 CONFIG)
endif()
# With the sanitizers the interpreter preloads their runtime for the Python tests.
set(RANDCUTS_SANITIZER_PRELOAD "")
if(RANDCUTS_SANITIZE)
  foreach(runtime libasan.so libubsan.so)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${runtime} OUTPUT_VARIABLE _rt
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(EXISTS "${_rt}")
      list(APPEND RANDCUTS_SANITIZER_PRELOAD "${_rt}")
    endif()
  endforeach()
  string(REPLACE ";" ":" RANDCUTS_SANITIZER_PRELOAD "${RANDCUTS_SANITIZER_PRELOAD}")
endif()
if(Python3_FOUND AND pybind11_FOUND AND (NOT RANDCUTS_SANITIZE OR RANDCUTS_SANITIZER_PRELOAD))
  set(_randcuts_python_default ON)
else()
  set(_randcuts_python_default OFF)
endif()
option(RANDCUTS_BUILD_PYTHON "Build the Python module randcuts (pybind11)" ${_randcuts_python_default})

if(RANDCUTS_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

if(RANDCUTS_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(RANDCUTS_INSTALL)
  include(cmake/install.cmake)
endif()
