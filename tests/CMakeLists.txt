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
)
foreach(t ${RANDCUTS_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE randcuts_test_support GTest::gtest_main)
  add_dependencies(${t} randcuts)
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "RANDCUTS_CLI=$<TARGET_FILE:randcuts>")
endforeach()
