// Example randcuts plugin: random geodesic Voronoi partitions.
//
// Each sample draws a number of regions K uniformly from [k_min, k_max] and K
// distinct seed faces (uniformly, or with probability proportional to face
// area), then gives every face to its nearest seed along the dual graph's
// traversal costs (centroid distance / concavity weight, paper §4). Regions
// therefore meet where traversal gets expensive: at concave creases and at
// the midpoints between seeds. Unlike K-means (§5.1) the seeds never move,
// so one sample costs one multi-source Dijkstra; the randomness of K and of
// the seeds does the exploring.
//
// Build against an installed randcuts (see README.md in this folder):
//   cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build
//   randcuts --plugin build/librandcuts_voronoi.so list
#include <randcuts/randcuts.h>

#include <algorithm>
#include <memory>
#include <vector>

namespace {

using namespace randcuts;

struct VoronoiOptions {
  int k_min = 4;
  int k_max = 12;
  bool area_seeding = true;

  static VoronoiOptions from(const OptionValues& v) {
    VoronoiOptions o;
    o.k_min = static_cast<int>(v.get_int("k_min", 2, 1000));
    o.k_max = static_cast<int>(v.get_int("k_max", o.k_min, 1000));
    o.area_seeding = v.get_choice("seeding", {"area", "uniform"}) == "area";
    return o;
  }
};

class VoronoiSegmenter final : public Segmenter {
 public:
  explicit VoronoiSegmenter(VoronoiOptions o) : options_(o) {}

  void prepare(const DualGraph& graph) override {
    cumulative_area_.resize(graph.num_nodes());
    double total = 0;
    for (int u = 0; u < graph.num_nodes(); ++u) cumulative_area_[u] = total += graph.node_area[u];
  }

  Segmentation sample(const DualGraph& graph, Rng& rng) override {
    const int n = graph.num_nodes();
    const int k = std::min<int>(n, options_.k_min + static_cast<int>(uniform_index(rng, options_.k_max - options_.k_min + 1)));
    seeds_.clear();
    // Distinct seeds; a repeated draw is drawn again (bounded, for tiny meshes).
    for (int attempt = 0; static_cast<int>(seeds_.size()) < k && attempt < 64 * k; ++attempt) {
      const int s = options_.area_seeding ? area_weighted_node(rng) : static_cast<int>(uniform_index(rng, n));
      if (std::find(seeds_.begin(), seeds_.end(), s) == seeds_.end()) seeds_.push_back(s);
    }
    paths_.run(graph, graph.incident_traversal_cost, seeds_, dist_, &nearest_);
    Segmentation out;
    out.labels.resize(n);
    const int unseeded = static_cast<int>(seeds_.size());
    for (int u = 0; u < n; ++u) {
      // A component without a seed stays one region of its own.
      out.labels[u] = nearest_[u] >= 0 ? nearest_[u] : unseeded + graph.component[u];
    }
    out.num_segments = compact_labels(out.labels);
    out.score = normalized_cut_score(graph, out.labels, out.num_segments);
    return out;
  }

 private:
  int area_weighted_node(Rng& rng) const {
    const double x = uniform01(rng) * cumulative_area_.back();
    const auto it = std::upper_bound(cumulative_area_.begin(), cumulative_area_.end(), x);
    return static_cast<int>(std::min<std::ptrdiff_t>(it - cumulative_area_.begin(), cumulative_area_.size() - 1));
  }

  VoronoiOptions options_;
  std::vector<double> cumulative_area_;
  std::vector<int> seeds_, nearest_;
  std::vector<double> dist_;
  ShortestPaths paths_;
};

MethodInfo voronoi_method() {
  MethodInfo m;
  m.name = "voronoi";
  m.description = "example plugin: geodesic Voronoi regions of K random seed faces (K random in [k_min, k_max])";
  m.options = {{"k_min", "4", "fewest regions per sample"},
               {"k_max", "12", "most regions per sample"},
               {"seeding", "area", "seed faces drawn proportional to area (area) or uniformly (uniform)"}};
  m.create_segmenter = [](const OptionValues& v, const Registry&) -> std::unique_ptr<Segmenter> {
    return std::make_unique<VoronoiSegmenter>(VoronoiOptions::from(v));
  };
  return m;
}

}  // namespace

RANDCUTS_PLUGIN(registry) { registry.add(voronoi_method()); }
