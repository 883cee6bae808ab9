include(GoogleTest)

add_library(randcuts_test_support STATIC example_segmenter.cpp test_support.cpp)
target_link_libraries(randcuts_test_support PUBLIC randcuts_harness GTest::gtest)
target_compile_definitions(randcuts_test_support PUBLIC
  RANDCUTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RANDCUTS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  RANDCUTS_CLI="$<TARGET_FILE:randcuts>")

set(RANDCUTS_TESTS
  test_mesh_io
  test_dual_graph
  test_max_flow
  test_segmenters
  test_partition
  test_registry
  test_outputs
  test_cli
  test_metrics
  test_eval
  test_baselines
  test_experiments
  test_boundary_refinement
)
foreach(t ${RANDCUTS_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE randcuts_test_support GTest::gtest_main)
  add_dependencies(${t} randcuts)
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "RANDCUTS_CLI=$<TARGET_FILE:randcuts>")
endforeach()

# Report scripts on a tiny synthetic result set (Debian's Python with numpy/matplotlib).
find_program(RANDCUTS_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT RANDCUTS_SYSTEM_PYTHON)
  find_program(RANDCUTS_SYSTEM_PYTHON NAMES python3 REQUIRED)
endif()
add_test(NAME reports.scripts
  COMMAND ${RANDCUTS_SYSTEM_PYTHON} -m unittest tests/python/test_reports.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Every experiment at its default size (the data-dependent parts skip without the data).
add_test(NAME experiments.default_size
  COMMAND ${CMAKE_COMMAND} -E env RANDCUTS_CLI=$<TARGET_FILE:randcuts>
          ${RANDCUTS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/run_default_experiments.py
          ${CMAKE_BINARY_DIR}/ci-experiments)
set_tests_properties(experiments.default_size PROPERTIES TIMEOUT 1500)
