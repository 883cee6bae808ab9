// Dijkstra on the dual graph, reusing its buffers across calls (the
// segmenters run it thousands of times). Costs are given per incidence (the
// CSR layout of DualGraph) so the inner loop reads them sequentially;
// DualGraph::incident_traversal_cost holds the traversal costs that way.
#pragma once

#include "algorithms/dual_graph.h"

#include <limits>
#include <span>
#include <vector>

namespace randcuts {

constexpr double kUnreachable = std::numeric_limits<double>::infinity();

// Per-incidence copy of per-arc costs: out[k] = arc_cost[graph.incident_arc[k]].
std::vector<double> incidence_costs(const DualGraph& graph, std::span<const double> arc_cost);

// Optional bound on a search: only nodes within max_distance are settled
// (others report kUnreachable). If `target` >= 0, the bound tightens to
// target_factor * D once the target settles at distance D.
struct SearchLimit {
  double max_distance = kUnreachable;
  int target = -1;
  double target_factor = kUnreachable;
};

class ShortestPaths {
 public:
  // Multi-source Dijkstra. dist[u] = distance from the nearest source
  // (kUnreachable if none); if `nearest` is given, nearest[u] = index into
  // `sources` of that source (-1 if unreachable). Ties are broken the same
  // way on every run: deterministic. If `region` is given, paths only cross
  // arcs whose two nodes have the same region value. `source_dist` (optional)
  // gives each source an initial distance.
  void run(const DualGraph& graph, std::span<const double> incidence_cost, std::span<const int> sources,
           std::vector<double>& dist, std::vector<int>* nearest = nullptr, const int* region = nullptr,
           std::span<const double> source_dist = {}, const SearchLimit& limit = {});

  // Nodes settled by the last run.
  int settled() const { return settled_; }

 private:
  // Indexed 4-ary min-heap keyed by dist, decrease-key in place: fewer
  // entries and shallower sifts than a lazy binary heap. (Storing the keys
  // inside the entries measured slower: 16-byte entries move more memory.)
  void push_or_decrease(int v, const double* key);
  int pop(const double* key);
  std::vector<int> heap_;
  std::vector<int> position_;  // index in heap_, -1 never queued, -2 done
  int settled_ = 0;
};

}  // namespace randcuts
