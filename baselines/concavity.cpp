#include "baselines/concavity.h"

#include "algorithms/errors.h"
#include "algorithms/hierarchical_segmenter.h"
#include "algorithms/registry.h"

#include <algorithm>

namespace randcuts {

std::vector<double> concavity_edge_function(const DualGraph& graph) {
  std::vector<double> f(graph.num_arcs());
  for (int a = 0; a < graph.num_arcs(); ++a) f[a] = 1.0 - graph.concavity_weight[a];
  return f;
}

std::vector<int> segment_from_edge_function(const DualGraph& graph, const std::vector<double>& f, int k) {
  if (static_cast<int>(f.size()) != graph.num_arcs()) {
    throw InvalidArgumentError("segment_from_edge_function: expected one value per arc");
  }
  DualGraph g = graph;
  for (int a = 0; a < g.num_arcs(); ++a) g.cut_cost[a] = g.edge_length[a] * std::max(1.0 - f[a], 1e-12);
  HierarchicalOptions o;
  o.k = std::max(k, 1);
  o.r = 0.0;
  HierarchicalSegmenter greedy(o);
  Rng unused(0);
  return greedy.sample(g, unused).labels;
}

MethodInfo concavity_method() {
  MethodInfo m;
  m.name = "concavity";
  m.description = "baseline: local concavity 1 - w(theta) only, no global analysis (paper Fig. 8)";
  m.options = {{"k_default", "10", "segments for `segment -k auto` (the edge function has no stopping rule)"}};
  m.edge_function = [](const MeshContext& ctx, const OptionValues&) { return concavity_edge_function(ctx.graph); };
  m.segment = [](const MeshContext& ctx, int k, const OptionValues& v) {
    const int kk = k > 0 ? k : static_cast<int>(v.get_int("k_default", 1, 1 << 20));
    return segment_from_edge_function(ctx.graph, concavity_edge_function(ctx.graph), kk);
  };
  return m;
}

}  // namespace randcuts
