// The noise experiment's mesh variant (paper §6.4), also made by `randcuts transform --noise`.
#pragma once

#include "algorithms/graph/dual_graph.h"
#include "algorithms/mesh/mesh.h"

#include <cstdint>

namespace randcuts {

// Vertices moved along a uniformly random direction by N(0, sigma_edges * mean_edge)
// (same connectivity).
TriangleMesh add_vertex_noise(const TriangleMesh& mesh, double sigma_edges, double mean_edge, uint64_t seed);
// Mean length of the dual graph's arcs' mesh edges.
double mean_edge_length(const DualGraph& g);

}  // namespace randcuts
