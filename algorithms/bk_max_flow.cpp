#include "algorithms/bk_max_flow.h"

#include <algorithm>
#include <limits>

namespace randcuts {

namespace {
constexpr int kInfiniteDistance = std::numeric_limits<int>::max();
}

BoykovKolmogorovFlow::BoykovKolmogorovFlow(const DualGraph& graph) : graph_(graph) {
  const int n = graph.num_nodes();
  const int m = static_cast<int>(graph.neighbor.size());
  sister_.assign(m, -1);
  owner_.resize(m);
  // Incidences of one arc come in pairs: record where each arc was seen first.
  std::vector<int> first_incidence(graph.num_arcs(), -1);
  for (int u = 0; u < n; ++u) {
    for (int k = graph.offsets[u]; k < graph.offsets[u + 1]; ++k) {
      owner_[k] = u;
      const int a = graph.incident_arc[k];
      if (first_incidence[a] < 0) {
        first_incidence[a] = k;
      } else {
        sister_[k] = first_incidence[a];
        sister_[first_incidence[a]] = k;
      }
    }
  }
  residual_.assign(m, 0);
  parent_.assign(n, kNone);
  is_sink_.assign(n, 0);
  timestamp_.assign(n, 0);
  dist_.assign(n, 0);
  next_.assign(n, -1);
}

void BoykovKolmogorovFlow::set_active(int u) {
  if (next_[u] >= 0) return;
  if (queue_last_ >= 0) next_[queue_last_] = u;
  else queue_first_ = u;
  queue_last_ = u;
  next_[u] = u;
}

int BoykovKolmogorovFlow::next_active() {
  while (queue_first_ >= 0) {
    const int u = queue_first_;
    if (next_[u] == u) {
      queue_first_ = queue_last_ = -1;
    } else {
      queue_first_ = next_[u];
    }
    next_[u] = -1;
    if (parent_[u] != kNone) return u;  // skip nodes that became free
  }
  return -1;
}

int64_t BoykovKolmogorovFlow::solve(const std::vector<int64_t>& capacity, int s, int t) {
  const int m = static_cast<int>(residual_.size());
  for (int k = 0; k < m; ++k) residual_[k] = capacity[graph_.incident_arc[k]];
  std::fill(parent_.begin(), parent_.end(), kNone);
  std::fill(next_.begin(), next_.end(), -1);
  std::fill(timestamp_.begin(), timestamp_.end(), 0);
  std::fill(dist_.begin(), dist_.end(), 0);
  queue_first_ = queue_last_ = -1;
  orphans_.clear();
  time_ = 0;
  parent_[s] = kTerminal;
  is_sink_[s] = 0;
  dist_[s] = 1;
  set_active(s);
  parent_[t] = kTerminal;
  is_sink_[t] = 1;
  dist_[t] = 1;
  set_active(t);

  int64_t flow = 0;
  int current = -1;
  const int* offsets = graph_.offsets.data();
  const int* head = graph_.neighbor.data();
  for (;;) {
    int u = current;
    if (u >= 0) {
      current = -1;
      if (parent_[u] == kNone) u = -1;
    }
    if (u < 0) {
      u = next_active();
      if (u < 0) break;
    }
    // Growth: look for a path from the tree of u into the other tree.
    int middle = -1;
    if (!is_sink_[u]) {
      for (int k = offsets[u]; k < offsets[u + 1]; ++k) {
        if (residual_[k] == 0) continue;
        const int v = head[k];
        if (parent_[v] == kNone) {
          is_sink_[v] = 0;
          parent_[v] = sister_[k];
          timestamp_[v] = timestamp_[u];
          dist_[v] = dist_[u] + 1;
          set_active(v);
        } else if (is_sink_[v]) {
          middle = k;
          break;
        } else if (timestamp_[v] <= timestamp_[u] && dist_[v] > dist_[u]) {
          parent_[v] = sister_[k];
          timestamp_[v] = timestamp_[u];
          dist_[v] = dist_[u] + 1;
        }
      }
    } else {
      for (int k = offsets[u]; k < offsets[u + 1]; ++k) {
        if (residual_[sister_[k]] == 0) continue;
        const int v = head[k];
        if (parent_[v] == kNone) {
          is_sink_[v] = 1;
          parent_[v] = sister_[k];
          timestamp_[v] = timestamp_[u];
          dist_[v] = dist_[u] + 1;
          set_active(v);
        } else if (!is_sink_[v]) {
          middle = sister_[k];
          break;
        } else if (timestamp_[v] <= timestamp_[u] && dist_[v] > dist_[u]) {
          parent_[v] = sister_[k];
          timestamp_[v] = timestamp_[u];
          dist_[v] = dist_[u] + 1;
        }
      }
    }
    ++time_;
    if (middle < 0) continue;
    current = u;  // u may have more paths: continue with it
    augment(middle);
    // Adoption.
    while (!orphans_.empty()) {
      const int o = orphans_.front();
      orphans_.pop_front();
      if (is_sink_[o]) adopt_sink_orphan(o);
      else adopt_source_orphan(o);
    }
  }
  // Flow value = total pushed out of s (residual bookkeeping avoids a separate counter).
  for (int k = offsets[s]; k < offsets[s + 1]; ++k) flow += capacity[graph_.incident_arc[k]] - residual_[k];
  return flow;
}

void BoykovKolmogorovFlow::augment(int middle) {
  const int* head = graph_.neighbor.data();
  int64_t b = residual_[middle];
  for (int v = owner_[middle];;) {
    const int a = parent_[v];
    if (a == kTerminal) break;
    b = std::min(b, residual_[sister_[a]]);
    v = head[a];
  }
  for (int v = head[middle];;) {
    const int a = parent_[v];
    if (a == kTerminal) break;
    b = std::min(b, residual_[a]);
    v = head[a];
  }
  residual_[middle] -= b;
  residual_[sister_[middle]] += b;
  for (int v = owner_[middle];;) {  // source tree: flow runs parent -> v
    const int a = parent_[v];
    if (a == kTerminal) break;
    residual_[a] += b;
    residual_[sister_[a]] -= b;
    const int next = head[a];
    if (residual_[sister_[a]] == 0) {
      parent_[v] = kOrphan;
      orphans_.push_front(v);
    }
    v = next;
  }
  for (int v = head[middle];;) {  // sink tree: flow runs v -> parent
    const int a = parent_[v];
    if (a == kTerminal) break;
    residual_[a] -= b;
    residual_[sister_[a]] += b;
    const int next = head[a];
    if (residual_[a] == 0) {
      parent_[v] = kOrphan;
      orphans_.push_front(v);
    }
    v = next;
  }
}

void BoykovKolmogorovFlow::adopt_source_orphan(int u) {
  const int* offsets = graph_.offsets.data();
  const int* head = graph_.neighbor.data();
  int best = -1, best_dist = kInfiniteDistance;
  for (int k = offsets[u]; k < offsets[u + 1]; ++k) {
    if (residual_[sister_[k]] == 0) continue;  // need residual v -> u
    int v = head[k];
    if (is_sink_[v] || parent_[v] == kNone) continue;
    // Does v still hang from the source? Walk up, using timestamps as a cache.
    int d = 0;
    for (int w = v;;) {
      if (timestamp_[w] == time_) {
        d += dist_[w];
        break;
      }
      const int a = parent_[w];
      ++d;
      if (a == kTerminal) {
        timestamp_[w] = time_;
        dist_[w] = 1;
        break;
      }
      if (a == kOrphan) {
        d = kInfiniteDistance;
        break;
      }
      w = head[a];
    }
    if (d == kInfiniteDistance) continue;
    if (d < best_dist) {
      best = k;
      best_dist = d;
    }
    for (int w = v; timestamp_[w] != time_; w = head[parent_[w]]) {
      timestamp_[w] = time_;
      dist_[w] = d--;
    }
  }
  if (best >= 0) {
    parent_[u] = best;
    timestamp_[u] = time_;
    dist_[u] = best_dist + 1;
    return;
  }
  parent_[u] = kNone;  // u becomes free
  for (int k = offsets[u]; k < offsets[u + 1]; ++k) {
    const int v = head[k];
    if (is_sink_[v] || parent_[v] == kNone) continue;
    if (residual_[sister_[k]] > 0) set_active(v);
    const int a = parent_[v];
    if (a != kTerminal && a != kOrphan && head[a] == u) {
      parent_[v] = kOrphan;
      orphans_.push_back(v);
    }
  }
}

void BoykovKolmogorovFlow::adopt_sink_orphan(int u) {
  const int* offsets = graph_.offsets.data();
  const int* head = graph_.neighbor.data();
  int best = -1, best_dist = kInfiniteDistance;
  for (int k = offsets[u]; k < offsets[u + 1]; ++k) {
    if (residual_[k] == 0) continue;  // need residual u -> v
    int v = head[k];
    if (!is_sink_[v] || parent_[v] == kNone) continue;
    int d = 0;
    for (int w = v;;) {
      if (timestamp_[w] == time_) {
        d += dist_[w];
        break;
      }
      const int a = parent_[w];
      ++d;
      if (a == kTerminal) {
        timestamp_[w] = time_;
        dist_[w] = 1;
        break;
      }
      if (a == kOrphan) {
        d = kInfiniteDistance;
        break;
      }
      w = head[a];
    }
    if (d == kInfiniteDistance) continue;
    if (d < best_dist) {
      best = k;
      best_dist = d;
    }
    for (int w = v; timestamp_[w] != time_; w = head[parent_[w]]) {
      timestamp_[w] = time_;
      dist_[w] = d--;
    }
  }
  if (best >= 0) {
    parent_[u] = best;
    timestamp_[u] = time_;
    dist_[u] = best_dist + 1;
    return;
  }
  parent_[u] = kNone;
  for (int k = offsets[u]; k < offsets[u + 1]; ++k) {
    const int v = head[k];
    if (!is_sink_[v] || parent_[v] == kNone) continue;
    if (residual_[k] > 0) set_active(v);
    const int a = parent_[v];
    if (a != kTerminal && a != kOrphan && head[a] == u) {
      parent_[v] = kOrphan;
      orphans_.push_back(v);
    }
  }
}

}  // namespace randcuts
