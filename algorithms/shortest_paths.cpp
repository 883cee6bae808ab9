#include "algorithms/shortest_paths.h"

#include "algorithms/errors.h"

#include <algorithm>

namespace randcuts {

std::vector<double> incidence_costs(const DualGraph& graph, std::span<const double> arc_cost) {
  std::vector<double> out(graph.incident_arc.size());
  for (size_t k = 0; k < out.size(); ++k) out[k] = arc_cost[graph.incident_arc[k]];
  return out;
}

void ShortestPaths::push_or_decrease(int v, const double* key) {
  int i = position_[v];
  if (i < 0) {
    i = static_cast<int>(heap_.size());
    heap_.push_back(v);
  }
  int* h = heap_.data();
  const double kv = key[v];
  while (i > 0) {
    const int p = (i - 1) / 4;
    const int up = h[p];
    if (key[up] <= kv) break;
    h[i] = up;
    position_[up] = i;
    i = p;
  }
  h[i] = v;
  position_[v] = i;
}

int ShortestPaths::pop(const double* key) {
  const int top = heap_[0];
  position_[top] = -2;
  const int last = heap_.back();
  heap_.pop_back();
  const int n = static_cast<int>(heap_.size());
  if (n > 0) {
    int* h = heap_.data();
    const double kl = key[last];
    int i = 0;
    for (;;) {
      const int c = 4 * i + 1;
      if (c >= n) break;
      int best = c;
      double bk = key[h[c]];
      const int end = std::min(c + 4, n);
      for (int j = c + 1; j < end; ++j) {
        const double kj = key[h[j]];
        if (kj < bk) {
          bk = kj;
          best = j;
        }
      }
      if (bk >= kl) break;
      h[i] = h[best];
      position_[h[i]] = i;
      i = best;
    }
    h[i] = last;
    position_[last] = i;
  }
  return top;
}

void ShortestPaths::run(const DualGraph& graph, std::span<const double> incidence_cost, std::span<const int> sources,
                        std::vector<double>& dist, std::vector<int>* nearest, const int* region,
                        std::span<const double> source_dist, const SearchLimit& limit) {
  const int n = graph.num_nodes();
  if (incidence_cost.size() != graph.incident_arc.size()) {
    throw InvalidArgumentError("ShortestPaths: expected one cost per incidence");
  }
  dist.assign(n, kUnreachable);
  if (nearest) nearest->assign(n, -1);
  position_.assign(n, -1);
  heap_.clear();
  double* key = dist.data();
  for (size_t i = 0; i < sources.size(); ++i) {
    const int s = sources[i];
    const double d0 = source_dist.empty() ? 0.0 : source_dist[i];
    if (d0 < dist[s]) {
      dist[s] = d0;
      if (nearest) (*nearest)[s] = static_cast<int>(i);
      push_or_decrease(s, key);
    }
  }
  const int* offsets = graph.offsets.data();
  const int* nbr = graph.neighbor.data();
  const double* cost = incidence_cost.data();
  int* near = nearest ? nearest->data() : nullptr;
  double max_distance = limit.max_distance;
  settled_ = 0;
  while (!heap_.empty()) {
    if (key[heap_[0]] > max_distance) {
      // Everything still queued lies beyond the bound: report it unreachable.
      for (int v : heap_) {
        key[v] = kUnreachable;
        position_[v] = -1;
        if (near) near[v] = -1;
      }
      heap_.clear();
      break;
    }
    const int u = pop(key);
    const double d = key[u];
    ++settled_;
    if (u == limit.target) max_distance = std::min(max_distance, limit.target_factor * d);
    if (!region && !near) {  // the hot case (min-cut seeds): no labels to carry
      for (int k = offsets[u]; k < offsets[u + 1]; ++k) {
        const int v = nbr[k];
        const double nd = d + cost[k];
        if (nd < key[v]) {
          key[v] = nd;
          push_or_decrease(v, key);
        }
      }
      continue;
    }
    for (int k = offsets[u]; k < offsets[u + 1]; ++k) {
      const int v = nbr[k];
      if (region && region[v] != region[u]) continue;
      const double nd = d + cost[k];
      if (nd < key[v]) {
        key[v] = nd;
        if (near) near[v] = near[u];
        push_or_decrease(v, key);
      }
    }
  }
}

}  // namespace randcuts
