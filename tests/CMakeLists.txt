include(GoogleTest)

add_library(randcuts_test_support STATIC example_segmenter.cpp test_support.cpp)
target_link_libraries(randcuts_test_support PUBLIC randcuts_harness GTest::gtest)
# Paths only in test_support.cpp (PRIVATE): the test sources stay free of
# absolute paths, so a compiler cache shares them between checkouts.
target_compile_definitions(randcuts_test_support PRIVATE
  RANDCUTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RANDCUTS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  RANDCUTS_CLI="$<TARGET_FILE:randcuts>")

# Plugins the tests load: the example plugin (examples/plugin, built here from
# the same source the out-of-tree test builds against the installed package)
# and bad plugins, one per failure the loader must report.
set(RANDCUTS_TEST_PLUGINS missing_entry_point wrong_abi duplicate_name throws edge_function fails_on_small)
foreach(p ${RANDCUTS_TEST_PLUGINS})
  add_library(test_plugin_${p} MODULE plugins/${p}.cpp)
  target_link_libraries(test_plugin_${p} PRIVATE randcuts_library)
endforeach()
add_library(test_plugin_voronoi MODULE ${PROJECT_SOURCE_DIR}/examples/plugin/voronoi_plugin.cpp)
target_link_libraries(test_plugin_voronoi PRIVATE randcuts_library)
set_target_properties(test_plugin_voronoi PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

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
  test_study_kmeans_walks
  test_study_primitives_sdf
  test_core_extraction
  test_experiments
  test_plugins
  test_outside_results
  test_references
  test_shards
  test_fuzz_regressions
  test_registration
  test_deformation
  test_boundary_refinement
  test_settings
  test_checkpoint
  test_study
  test_cli_flags
  test_large_meshes
  test_datasets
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
# Every experiment at its default size, one test each (SKIPPED when the data it
# needs is absent), then the stability table from all of them.
set(RANDCUTS_DEFAULT_EXPERIMENTS convergence timing noise tessellation pose intra-class randomization registration
    deformation)
foreach(e ${RANDCUTS_DEFAULT_EXPERIMENTS})
  add_test(NAME experiments.default_size.${e}
    COMMAND ${CMAKE_COMMAND} -E env RANDCUTS_CLI=$<TARGET_FILE:randcuts>
            ${RANDCUTS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/run_default_experiments.py
            ${e} ${PROJECT_BINARY_DIR}/ci-experiments)
  set_tests_properties(experiments.default_size.${e} PROPERTIES TIMEOUT 1500 SKIP_RETURN_CODE 77
                       FIXTURES_SETUP default_experiments)
endforeach()
add_test(NAME experiments.default_size.stability_table
  COMMAND ${RANDCUTS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/run_default_experiments.py
          --table ${PROJECT_BINARY_DIR}/ci-experiments)
set_tests_properties(experiments.default_size.stability_table PROPERTIES SKIP_RETURN_CODE 77
                     FIXTURES_REQUIRED default_experiments)

add_dependencies(test_plugins test_plugin_voronoi)
foreach(p ${RANDCUTS_TEST_PLUGINS})
  add_dependencies(test_plugins test_plugin_${p})
endforeach()
target_compile_definitions(test_plugins PRIVATE RANDCUTS_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:test_plugin_voronoi>")
target_compile_definitions(test_datasets PRIVATE RANDCUTS_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:test_plugin_voronoi>")
add_dependencies(test_datasets test_plugin_fails_on_small)

# The installed package: cmake --install into a scratch prefix, the example
# plugin and the example library program built out of tree against it with
# find_package, then run through list/partition/segment/eval/experiment.
add_test(NAME package.installed_plugin_out_of_tree
  COMMAND ${RANDCUTS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/package/test_installed_package.py
          --build ${PROJECT_BINARY_DIR} --source ${PROJECT_SOURCE_DIR} --cmake ${CMAKE_COMMAND}
          --work ${PROJECT_BINARY_DIR}/package-test)
set_tests_properties(package.installed_plugin_out_of_tree PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)

# The independent Python implementation of the benchmark metrics against
# `randcuts compare`, on benchmark models (SKIPPED without the data).
add_test(NAME metrics.python_reference_agrees
  COMMAND ${CMAKE_COMMAND} -E env RANDCUTS_CLI=$<TARGET_FILE:randcuts>
          ${RANDCUTS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/check_metrics_reference.py)
set_tests_properties(metrics.python_reference_agrees PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# `randcuts submit` on a single-node Slurm cluster the test starts itself (slurm-wlm, munge; ~1 min);
# reports skipped (77) with the reason when the daemons cannot start, the eval part without the data.
add_test(NAME slurm.submit
  COMMAND ${CMAKE_COMMAND} -E env RANDCUTS_CLI=$<TARGET_FILE:randcuts>
          ${RANDCUTS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_submit.py ${PROJECT_BINARY_DIR}/slurm-ci)
set_tests_properties(slurm.submit PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)

# libFuzzer targets (tests/fuzz): a clang build of the readers with ASan +
# UBSan, each target fuzzed for RANDCUTS_FUZZ_SECONDS (CI: 15) after
# replaying its regression corpus. SKIPPED when clang-14/libFuzzer is missing.
set(RANDCUTS_FUZZ_SECONDS 15 CACHE STRING "seconds per fuzz target in the fuzz.all test")
add_test(NAME fuzz.all
  COMMAND ${RANDCUTS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/build_and_run.py
          --source ${CMAKE_CURRENT_SOURCE_DIR}/fuzz --build ${PROJECT_BINARY_DIR}/fuzz --cmake ${CMAKE_COMMAND}
          --seconds ${RANDCUTS_FUZZ_SECONDS})
set_tests_properties(fuzz.all PROPERTIES TIMEOUT 1800 SKIP_RETURN_CODE 77 RUN_SERIAL ON)

# The reports' mesh readers against the C++ reader, and the lossless PLY outputs.
add_test(NAME reports.meshio
  COMMAND ${CMAKE_COMMAND} -E env RANDCUTS_CLI=$<TARGET_FILE:randcuts>
          ${RANDCUTS_SYSTEM_PYTHON} -m unittest tests/python/test_meshio.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Every output file is written through a temporary file and a rename.
# Faults (tests/faults): kill -9, SIGINT and SIGTERM at moments from each long
# command's own progress, then a rerun that must equal an uninterrupted run;
# full disks, file-size limits, unwritable folders, stale result folders.
add_test(NAME faults.signals
  COMMAND ${RANDCUTS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/faults/fault_matrix.py --cli $<TARGET_FILE:randcuts>
          --work ${PROJECT_BINARY_DIR}/fault-matrix --out ${PROJECT_BINARY_DIR}/fault-matrix/matrix.json)
set_tests_properties(faults.signals PROPERTIES TIMEOUT 2400 SKIP_RETURN_CODE 77)
add_test(NAME faults.storage
  COMMAND ${RANDCUTS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/faults/storage_faults.py --cli $<TARGET_FILE:randcuts>
          --work ${PROJECT_BINARY_DIR}/storage-faults)
set_tests_properties(faults.storage PROPERTIES TIMEOUT 600)
add_test(NAME outputs.atomic_writers
  COMMAND ${RANDCUTS_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/check_atomic_writers.py ${PROJECT_SOURCE_DIR})
# scripts/demo.sh end to end on an STL mesh (the elephant converted by `randcuts transform`).
if(RANDCUTS_VIEWER_ENABLED)
  set(_expect_view 1)
else()
  set(_expect_view 0)
endif()
add_test(NAME demo.stl
  COMMAND ${CMAKE_COMMAND} -E env RANDCUTS_BUILD=${PROJECT_BINARY_DIR} RANDCUTS_PYTHON=${RANDCUTS_SYSTEM_PYTHON}
          RANDCUTS_CLI=$<TARGET_FILE:randcuts> RANDCUTS_EXPECT_VIEW=${_expect_view}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/demo_stl.sh ${PROJECT_BINARY_DIR}/ci-demo-stl)
set_tests_properties(demo.stl PROPERTIES TIMEOUT 300)
# The quick start's core program (RANDCUTS_FULL_PROGRAM=OFF) built on its own and checked.
add_test(NAME demo.core_program
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demo_core_program.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/ci-core-program
          $<TARGET_FILE:randcuts>)
set_tests_properties(demo.core_program PROPERTIES TIMEOUT 1800)
# The viewer in headless Chromium (playwright-core); screenshots in build/viewer-test/.
if(RANDCUTS_VIEWER_ENABLED)
  add_test(NAME viewer.browser
    COMMAND ${RANDCUTS_NODE} ${PROJECT_SOURCE_DIR}/viewer/test/view_test.mjs
            --randcuts $<TARGET_FILE:randcuts> --out ${PROJECT_BINARY_DIR}/viewer-test)
else()
  add_test(NAME viewer.browser COMMAND sh -c "echo 'SKIPPED: the viewer is disabled (no Node.js or npm ci)'; exit 77")
endif()
set_tests_properties(viewer.browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# Our ICP against Open3D's on the same point sets (optional: skipped without
# Debian's python3-open3d, which the set-up command installs).
add_test(NAME registration.open3d_check
  COMMAND ${RANDCUTS_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/harness/tools/open3d_icp_check.py
          --randcuts $<TARGET_FILE:randcuts> -o ${PROJECT_BINARY_DIR}/open3d_icp_check.csv)
set_tests_properties(registration.open3d_check PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# The results ledger: README numbers against docs/results/ and the seals
# (ledger.readme_agrees), entries older than the code they depend on
# (ledger.fresh; SKIPPED without git history), and the quality guards: the
# §7.2 pipeline on 12 development models with K given and automatic, run
# again and compared with what the ledger records (quality.guards; SKIPPED
# without the data and in the sanitizer pass).
add_test(NAME ledger.readme_agrees
  COMMAND ${RANDCUTS_SYSTEM_PYTHON} -m unittest tests/python/test_ledger.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME ledger.fresh
  COMMAND ${RANDCUTS_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/harness/ledger/reproduce.py --check-stale)
set_tests_properties(ledger.fresh PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME quality.guards
  COMMAND ${CMAKE_COMMAND} -E env RANDCUTS_BUILD=${PROJECT_BINARY_DIR}
          ${RANDCUTS_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/harness/ledger/reproduce.py
          --verify guard-psb guard-psb-auto --work ${PROJECT_BINARY_DIR}/quality-guards)
set_tests_properties(quality.guards PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
