// Per-sample cost of each segmenter and the 400-iteration min-cut partition
// function per max-flow back end (the paper: 0.6 s per iteration, 4 minutes
// per 4K-face mesh).
#include "algorithms/hierarchical_segmenter.h"
#include "algorithms/kmeans_segmenter.h"
#include "algorithms/max_flow.h"
#include "algorithms/mincut_segmenter.h"
#include "algorithms/partition_function.h"
#include "harness/benchmarks/bench_meshes.h"

#include <benchmark/benchmark.h>

namespace randcuts::bench {
namespace {

template <typename S>
void sample_loop(benchmark::State& state, S& segmenter) {
  const DualGraph& g = elephant_graph(static_cast<int>(state.range(0)));
  segmenter.prepare(g);
  uint64_t i = 0;
  for (auto _ : state) {
    Rng rng(derive_seed(1, i++));
    benchmark::DoNotOptimize(segmenter.sample(g, rng).num_segments);
  }
  state.counters["faces"] = g.num_nodes();
}

void BM_MinCutSample(benchmark::State& state) {
  MinCutSegmenter s;
  sample_loop(state, s);
}
void BM_MinCutSampleEdmondsKarp(benchmark::State& state) {
  MinCutOptions o;
  o.max_flow = MaxFlowAlgorithm::EdmondsKarp;
  MinCutSegmenter s(o);
  sample_loop(state, s);
}
void BM_KMeansSample(benchmark::State& state) {
  KMeansSegmenter s;
  sample_loop(state, s);
}
void BM_HierarchicalSample(benchmark::State& state) {
  HierarchicalSegmenter s;
  sample_loop(state, s);
}
BENCHMARK(BM_MinCutSample)->Arg(1000)->Arg(4000)->Arg(16000)->Arg(64000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MinCutSampleEdmondsKarp)->Arg(1000)->Arg(4000)->Arg(16000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KMeansSample)->Arg(1000)->Arg(4000)->Arg(16000)->Arg(64000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HierarchicalSample)->Arg(1000)->Arg(4000)->Arg(16000)->Arg(64000)->Unit(benchmark::kMillisecond);

// 400 min-cut iterations on 4K faces on all cores (wall time), per back end.
void BM_MinCutPartition400(benchmark::State& state) {
  const auto algorithm = static_cast<MaxFlowAlgorithm>(state.range(0));
  const DualGraph& g = elephant_graph(4000);
  PartitionOptions o;
  o.samples = 400;
  for (auto _ : state) {
    MinCutOptions m;
    m.max_flow = algorithm;
    const PartitionResult r =
        compute_partition_function(g, [m] { return std::make_unique<MinCutSegmenter>(m); }, o);
    benchmark::DoNotOptimize(r.value.data());
  }
  state.SetLabel(to_string(algorithm));
}
BENCHMARK(BM_MinCutPartition400)
    ->DenseRange(0, 3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

// The max-flow alone on fixed capacities (the sample's penalized capacities of seed 1).
void BM_MaxFlowSolve(benchmark::State& state) {
  const auto algorithm = static_cast<MaxFlowAlgorithm>(state.range(0));
  const DualGraph& g = elephant_graph(4000);
  std::vector<int64_t> cap(g.num_arcs());
  for (int a = 0; a < g.num_arcs(); ++a) cap[a] = std::llround(g.cut_cost[a] * 1e9);
  MinCutSolver solver(g, algorithm);
  std::vector<char> side;
  int i = 0;
  for (auto _ : state) {
    const int s = (i * 7919) % g.num_nodes(), t = (i * 104729 + 13) % g.num_nodes();
    ++i;
    if (s != t) benchmark::DoNotOptimize(solver.solve(cap, s, t, side));
  }
  state.SetLabel(to_string(algorithm));
}
BENCHMARK(BM_MaxFlowSolve)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace randcuts::bench
