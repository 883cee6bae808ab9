// Boykov-Kolmogorov max-flow (Boykov & Kolmogorov, PAMI 2004) written for
// the dual graph's CSR arrays: no per-solve allocation, residuals stored per
// incidence next to the adjacency. Used by MinCutSolver as the default back
// end; Boost.Graph's implementation stays available for comparison.
#pragma once

#include "algorithms/dual_graph.h"

#include <cstdint>
#include <deque>
#include <vector>

namespace randcuts {

class BoykovKolmogorovFlow {
 public:
  explicit BoykovKolmogorovFlow(const DualGraph& graph);

  // Max flow from s to t with one capacity per undirected arc. Afterwards
  // residual_from(k) is the residual of incidence k (arc from the node that
  // owns k to neighbor[k]).
  int64_t solve(const std::vector<int64_t>& capacity, int s, int t);
  int64_t residual(int incidence) const { return residual_[incidence]; }

 private:
  static constexpr int kNone = -1, kTerminal = -2, kOrphan = -3;
  void set_active(int u);
  int next_active();
  void augment(int middle);  // middle: incidence from a source-tree node to a sink-tree node
  void adopt_source_orphan(int u);
  void adopt_sink_orphan(int u);

  const DualGraph& graph_;
  std::vector<int> sister_;     // incidence of the opposite direction
  std::vector<int> owner_;      // node owning each incidence
  std::vector<int64_t> residual_;
  std::vector<int> parent_;     // incidence from node to its tree parent, or kNone/kTerminal/kOrphan
  std::vector<char> is_sink_;
  std::vector<int> timestamp_, dist_;
  std::vector<int> next_;       // active list (next_[u] == u marks the tail), -1 = inactive
  int queue_first_ = -1, queue_last_ = -1;
  std::deque<int> orphans_;
  int time_ = 0;
};

}  // namespace randcuts
