// Reading meshes and building the dual graph (issue: "Reading plus building
// for a 1M-face mesh takes seconds").
#include "harness/benchmarks/bench_meshes.h"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace randcuts::bench {
namespace {

void BM_BuildDualGraph(benchmark::State& state) {
  const TriangleMesh& mesh = elephant_with_faces(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    DualGraph g = build_dual_graph(mesh);
    benchmark::DoNotOptimize(g.num_arcs());
  }
  state.counters["faces"] = mesh.num_faces();
  state.SetItemsProcessed(state.iterations() * mesh.num_faces());
}
BENCHMARK(BM_BuildDualGraph)->Arg(1000)->Arg(4000)->Arg(16000)->Arg(64000)->Unit(benchmark::kMillisecond);

// Read an OFF file of ~1.4M faces (elephant subdivided 4 times) and build its graph.
void BM_ReadAndBuildMillionFaces(benchmark::State& state) {
  const std::string path = (std::filesystem::temp_directory_path() / "randcuts_bench_1m.off").string();
  TriangleMesh big;
  {
    big = read_mesh(std::string(RANDCUTS_SOURCE_DIR) + "/datasets/meshes/elephant.off");
    for (int i = 0; i < 4; ++i) big = subdivide_midpoint(big);
    write_off(path, big);
  }
  for (auto _ : state) {
    TriangleMesh m = read_mesh(path);
    DualGraph g = build_dual_graph(m);
    benchmark::DoNotOptimize(g.num_arcs());
  }
  state.counters["faces"] = big.num_faces();
  state.counters["file_MB"] = std::filesystem::file_size(path) / 1e6;
  std::filesystem::remove(path);
}
BENCHMARK(BM_ReadAndBuildMillionFaces)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ReadOff(benchmark::State& state) {
  const std::string path = (std::filesystem::temp_directory_path() / "randcuts_bench_read.off").string();
  write_off(path, elephant_with_faces(static_cast<int>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(read_mesh(path).num_faces());
  std::filesystem::remove(path);
}
BENCHMARK(BM_ReadOff)->Arg(64000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace randcuts::bench
