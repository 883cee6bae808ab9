#include "harness/experiments/vertex_noise.h"

#include "algorithms/sampling/random.h"

namespace randcuts {

TriangleMesh add_vertex_noise(const TriangleMesh& mesh, double sigma_edges, double mean_edge, uint64_t seed) {
  TriangleMesh out = mesh;
  Rng rng(seed);
  for (auto& v : out.vertices) {
    Vec3 dir(standard_normal(rng), standard_normal(rng), standard_normal(rng));
    const double len = dir.norm();
    if (len > 0) dir /= len;
    v += dir * (standard_normal(rng) * sigma_edges * mean_edge);
  }
  return out;
}

double mean_edge_length(const DualGraph& g) {
  double s = 0;
  for (double l : g.edge_length) s += l;
  return g.num_arcs() > 0 ? s / g.num_arcs() : 0.0;
}

}  // namespace randcuts
