# The harness: the CLI (cli/), benchmark evaluation (evaluation/), the §6
# experiments (experiments/) and Google Benchmark programs (benchmarks/).
# Evaluation, experiments and the CLI commands form librandcuts_harness.so
# (randcuts::harness), so another program can serve its own registry with
# run_cli(); the `randcuts` program is main() around it.
if(NOT RANDCUTS_BUILD_CLI)
  return()
endif()

add_library(randcuts_harness SHARED
  cli/cli.cpp
  cli/checkpoint.cpp
  cli/cli_common.cpp
  cli/cmd_compare.cpp
  cli/cmd_eval.cpp
  cli/cmd_field.cpp
  cli/cmd_graph.cpp
  cli/cmd_info.cpp
  cli/cmd_list.cpp
  cli/cmd_partition.cpp
  cli/cmd_run.cpp
  cli/cmd_segment.cpp
  cli/cmd_submit.cpp
  cli/cmd_transform.cpp
  cli/cmd_view.cpp
  cli/view_display.cpp
  cli/stage_progress.cpp
  evaluation/benchmark_run.cpp
  evaluation/evaluation.cpp
  evaluation/model_result.cpp
  evaluation/reports_bridge.cpp
  experiments/vertex_noise.cpp
)
if(RANDCUTS_FULL_PROGRAM)
  target_sources(randcuts_harness PRIVATE
    cli/cmd_deform.cpp
    cli/cmd_experiment.cpp
    cli/cmd_register.cpp
    cli/cmd_study.cpp
    evaluation/study.cpp
    experiments/common.cpp
    experiments/convergence.cpp
    experiments/deformation.cpp
    experiments/experiments.cpp
    experiments/intra_class.cpp
    experiments/noise.cpp
    experiments/pose.cpp
    experiments/randomization.cpp
    experiments/settings.cpp
    experiments/registration.cpp
    experiments/tessellation.cpp
    experiments/timing.cpp
  )
else()
  # The core program (RANDCUTS_FULL_PROGRAM=OFF): these commands say how to build them.
  target_sources(randcuts_harness PRIVATE cli/cmd_not_built.cpp)
endif()
add_library(randcuts::harness ALIAS randcuts_harness)
set_target_properties(randcuts_harness PROPERTIES EXPORT_NAME harness
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_link_libraries(randcuts_harness PUBLIC randcuts_library PRIVATE CLI11::CLI11)
# The command files are compiled in two unity batches: each of them includes
# CLI11 (header-only in Debian's 2.1), whose inline code otherwise costs every
# file ~10 s of code generation (~2 min of the sanitizer build on 2 cores).
set_target_properties(randcuts_harness PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 9)
get_target_property(_harness_sources randcuts_harness SOURCES)
foreach(f ${_harness_sources})
  if(NOT f MATCHES "^cli/")
    set_source_files_properties(${f} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  endif()
endforeach()
# The viewer page template (viewer/, bundled by the build when Node.js is there).
set_source_files_properties(cli/cmd_view.cpp PROPERTIES COMPILE_DEFINITIONS
  "RANDCUTS_VIEWER_TEMPLATE_BUILD=\"${RANDCUTS_VIEWER_TEMPLATE}\";RANDCUTS_VIEWER_TEMPLATE_INSTALLED=\"${RANDCUTS_INSTALL_FULL_DATADIR}/viewer/randcuts-viewer.html\"")
if(TARGET randcuts_viewer)
  add_dependencies(randcuts_harness randcuts_viewer)
endif()

add_executable(randcuts cli/main.cpp)
target_link_libraries(randcuts PRIVATE randcuts_harness)

if(RANDCUTS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(randcuts_benchmarks
    benchmarks/bench_applications.cpp
    benchmarks/bench_baselines.cpp
    benchmarks/bench_dual_graph.cpp
    benchmarks/bench_python_overhead.cpp
    benchmarks/bench_segmenters.cpp
  )
  target_link_libraries(randcuts_benchmarks PRIVATE randcuts_harness benchmark::benchmark_main)
  target_compile_definitions(randcuts_benchmarks PRIVATE RANDCUTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Multi-resolution against exact sampling, one JSON line per mesh (README "Performance, large meshes").
  add_executable(randcuts_multires_agreement benchmarks/multires_agreement.cpp)
  target_link_libraries(randcuts_multires_agreement PRIVATE randcuts_harness)
endif()
