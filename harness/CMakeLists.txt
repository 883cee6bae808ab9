add_library(randcuts_harness STATIC
  cli.cpp
  cli_common.cpp
  cmd_compare.cpp
  cmd_eval.cpp
  cmd_experiment.cpp
  cmd_field.cpp
  cmd_graph.cpp
  cmd_info.cpp
  cmd_list.cpp
  cmd_partition.cpp
  cmd_run.cpp
  cmd_segment.cpp
  cmd_transform.cpp
  metrics.cpp
  progress.cpp
  outputs.cpp
  evaluation.cpp
  experiment_common.cpp
  experiment_convergence.cpp
  experiment_intra_class.cpp
  experiment_noise.cpp
  experiment_pose.cpp
  experiment_randomization.cpp
  experiment_tessellation.cpp
  experiment_timing.cpp
  experiments.cpp
  provenance.cpp
  reports_bridge.cpp
  segment_pipeline.cpp
)
add_dependencies(randcuts_harness randcuts_revision)
target_include_directories(randcuts_harness PUBLIC ${RANDCUTS_GENERATED_DIR})
target_compile_definitions(randcuts_harness PRIVATE RANDCUTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(randcuts_harness PUBLIC randcuts_registry randcuts_adapters randcuts_datasets CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(randcuts main.cpp)
target_link_libraries(randcuts PRIVATE randcuts_harness)

if(RANDCUTS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(randcuts_benchmarks
    benchmarks/bench_baselines.cpp
    benchmarks/bench_dual_graph.cpp
    benchmarks/bench_segmenters.cpp
  )
  target_link_libraries(randcuts_benchmarks PRIVATE randcuts_harness benchmark::benchmark_main)
  target_compile_definitions(randcuts_benchmarks PRIVATE RANDCUTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
