#include "algorithms/mincut_segmenter.h"

#include "algorithms/errors.h"
#include "algorithms/registry.h"

#include <algorithm>
#include <cmath>

namespace randcuts {

std::vector<OptionSpec> MinCutOptions::specs() {
  const MinCutOptions d;
  return {
      {"s", format_double(d.s), "size parameter: W = 400s+1 for d <= s, linear to 1 at d = 3s"},
      {"s_max", format_double(d.s_max), "if > s, draw s per sample uniformly from [s, s_max]; 0 = fixed s"},
      {"weight_noise", format_double(d.weight_noise),
       "sigma of per-sample log-normal noise on arc cut costs (randomized edge weights); 0 = off"},
      {"maxflow", to_string(d.max_flow), "max-flow back end: boykov-kolmogorov, push-relabel, edmonds-karp"},
  };
}

MinCutOptions MinCutOptions::from(const OptionValues& v) {
  MinCutOptions o;
  o.s = v.get_double("s", 1e-6, 0.5);
  o.s_max = v.get_double("s_max", 0.0, 0.5);
  if (o.s_max != 0.0 && o.s_max < o.s) throw InvalidArgumentError("option s_max must be 0 or >= s");
  o.weight_noise = v.get_double("weight_noise", 0.0, 10.0);
  o.max_flow = parse_max_flow_algorithm(v.get_choice("maxflow", max_flow_algorithm_names()));
  return o;
}

double mincut_distance_penalty(double d, double s) {
  const double high = 400.0 * s + 1.0;
  if (d <= s) return high;
  if (d >= 3.0 * s) return 1.0;
  return high + (1.0 - high) * (d - s) / (2.0 * s);
}

void MinCutSegmenter::prepare(const DualGraph& graph) {
  prepared_ = &graph;
  solver_ = std::make_unique<MinCutSolver>(graph, options_.max_flow);
  component_nodes_.assign(graph.num_components, {});
  component_area_.assign(graph.num_components, 0.0);
  for (int u = 0; u < graph.num_nodes(); ++u) {
    component_nodes_[graph.component[u]].push_back(u);
    component_area_[graph.component[u]] += graph.node_area[u];
  }
  eligible_.clear();
  for (int u = 0; u < graph.num_nodes(); ++u) {
    if (component_nodes_[graph.component[u]].size() >= 2) eligible_.push_back(u);
  }
  component_arcs_.clear();
  if (graph.num_components > 1) {
    component_arcs_.assign(graph.num_components, {});
    for (int a = 0; a < graph.num_arcs(); ++a) component_arcs_[graph.component[graph.arc_nodes[a][0]]].push_back(a);
  }
  capacity_.assign(graph.num_arcs(), 0);
  capacity_real_.assign(graph.num_arcs(), 0.0);
}

Segmentation MinCutSegmenter::sample(const DualGraph& graph, Rng& rng) {
  if (prepared_ != &graph) prepare(graph);
  Segmentation out;
  out.labels.assign(graph.num_nodes(), 0);
  out.num_segments = 1;
  if (eligible_.empty()) return out;  // no component with two faces: nothing to cut

  const int s = eligible_[uniform_index(rng, eligible_.size())];
  const int comp = graph.component[s];
  const auto& nodes = component_nodes_[comp];
  int t = s;
  while (t == s) t = nodes[uniform_index(rng, nodes.size())];
  const double size = options_.s_max > options_.s ? uniform_real(rng, options_.s, options_.s_max) : options_.s;

  // Relative distance of an arc from the seeds: with a = distance from s to
  // the nearer face of the arc and b likewise from t, d = min(a, b) / (a + b).
  // W(d) differs from 1 only if d < 3s; since |a - b| <= D = dist(s, t), that
  // needs min(a, b) < rho D with rho = 3s / (1 - 6s), hence max(a, b) < (1 + rho) D.
  // Both searches therefore stop at radius (1 + rho) D: arcs beyond it get
  // W = 1 exactly as a full search would give them.
  const double ramp_end = 3.0 * size;
  const double factor = ramp_end < 0.5 ? 1.0 + ramp_end / (1.0 - 2.0 * ramp_end) : kUnreachable;
  const int sources_s[1] = {s};
  const int sources_t[1] = {t};
  SearchLimit limit_s;
  limit_s.target = t;
  limit_s.target_factor = factor;
  paths_.run(graph, graph.incident_traversal_cost, sources_s, dist_s_, nullptr, nullptr, {}, limit_s);
  SearchLimit limit_t;
  limit_t.max_distance = factor * dist_s_[t];
  paths_.run(graph, graph.incident_traversal_cost, sources_t, dist_t_, nullptr, nullptr, {}, limit_t);
  const double radius = limit_t.max_distance;

  // Capacities of the arcs of this component; all others stay 0.
  auto for_each_arc = [&](auto&& fn) {
    if (component_arcs_.empty()) {
      for (int a = 0; a < graph.num_arcs(); ++a) fn(a);
    } else {
      for (int a : component_arcs_[comp]) fn(a);
    }
  };
  double max_capacity = 0.0;
  for_each_arc([&](int a) {
    const int u = graph.arc_nodes[a][0], v = graph.arc_nodes[a][1];
    const double da = std::min(dist_s_[u], dist_s_[v]);
    const double db = std::min(dist_t_[u], dist_t_[v]);
    double penalty = 1.0;
    if (da <= radius && db <= radius) {
      const double sum = da + db;
      penalty = mincut_distance_penalty(sum > 0 ? std::min(da, db) / sum : 0.0, size);
    }
    double c = graph.cut_cost[a] * penalty;
    if (options_.weight_noise > 0) c *= std::exp(options_.weight_noise * standard_normal(rng));
    capacity_real_[a] = c;
    max_capacity = std::max(max_capacity, c);
  });
  // Quantize to integers: 2^36 units for the largest capacity leaves headroom
  // for the sum over ~10^7 arcs in int64.
  const double scale = max_capacity > 0 ? 68719476736.0 / max_capacity : 0.0;
  std::fill(capacity_.begin(), capacity_.end(), 0);
  for_each_arc([&](int a) { capacity_[a] = std::llround(capacity_real_[a] * scale); });

  last_flow_ = solver_->solve(capacity_, s, t, source_side_);

  double area_source = 0.0;
  for (int u : nodes) {
    out.labels[u] = source_side_[u] ? 0 : 1;
    if (source_side_[u]) area_source += graph.node_area[u];
  }
  for (int u = 0; u < graph.num_nodes(); ++u) {
    if (graph.component[u] != comp) out.labels[u] = 1;
  }
  out.num_segments = 2;
  double cut = 0.0;
  for_each_arc([&](int a) {
    if (out.labels[graph.arc_nodes[a][0]] != out.labels[graph.arc_nodes[a][1]]) cut += graph.cut_cost[a];
  });
  const double area_sink = component_area_[comp] - area_source;
  double j = 0.0;
  if (cut > 0) j = cut / std::max(area_source, 1e-300) + cut / std::max(area_sink, 1e-300);
  out.score = j * std::sqrt(graph.total_area);
  return out;
}

MethodInfo mincut_method() {
  MethodInfo m;
  m.name = "mincut";
  m.description = "randomized s-t min cut with distance penalty W(d) (paper section 5.3; default)";
  m.options = MinCutOptions::specs();
  m.create_segmenter = [](const OptionValues& v, const Registry&) -> std::unique_ptr<Segmenter> {
    return std::make_unique<MinCutSegmenter>(MinCutOptions::from(v));
  };
  return m;
}

}  // namespace randcuts
