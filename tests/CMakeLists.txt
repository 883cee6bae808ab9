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

# The reports' mesh readers against the C++ reader, and the lossless PLY outputs.
add_test(NAME reports.meshio
  COMMAND ${CMAKE_COMMAND} -E env RANDCUTS_CLI=$<TARGET_FILE:randcuts>
          ${RANDCUTS_SYSTEM_PYTHON} -m unittest tests/python/test_meshio.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Every output file is written through a temporary file and a rename.
add_test(NAME outputs.atomic_writers
  COMMAND ${RANDCUTS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/check_atomic_writers.py ${PROJECT_SOURCE_DIR})
# scripts/demo.sh end to end on an STL mesh (the elephant converted by `randcuts transform`).
if(RANDCUTS_VIEWER_ENABLED)
  set(_expect_view 1)
else()
  set(_expect_view 0)
endif()
add_test(NAME demo.stl
  COMMAND ${CMAKE_COMMAND} -E env RANDCUTS_BUILD=${CMAKE_BINARY_DIR} RANDCUTS_PYTHON=${RANDCUTS_SYSTEM_PYTHON}
          RANDCUTS_CLI=$<TARGET_FILE:randcuts> RANDCUTS_EXPECT_VIEW=${_expect_view}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/demo_stl.sh ${CMAKE_BINARY_DIR}/ci-demo-stl)
set_tests_properties(demo.stl PROPERTIES TIMEOUT 300)
# The viewer in headless Chromium (playwright-core); screenshots in build/viewer-test/.
if(RANDCUTS_VIEWER_ENABLED)
  add_test(NAME viewer.browser
    COMMAND ${RANDCUTS_NODE} ${PROJECT_SOURCE_DIR}/viewer/test/view_test.mjs
            --randcuts $<TARGET_FILE:randcuts> --out ${CMAKE_BINARY_DIR}/viewer-test)
else()
  add_test(NAME viewer.browser COMMAND sh -c "echo 'SKIPPED: the viewer is disabled (no Node.js or npm ci)'; exit 77")
endif()
set_tests_properties(viewer.browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
