#include "harness/cli/view_display.h"

#include "algorithms/framework/errors.h"
#include "algorithms/mesh/decimation.h"
#include "algorithms/mesh/surface_transfer.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <limits>

namespace randcuts {

namespace {

Vec3 edge_midpoint(const TriangleMesh& mesh, const std::array<int, 2>& v) {
  return 0.5 * (mesh.vertices[v[0]] + mesh.vertices[v[1]]);
}

}  // namespace

ViewDisplay make_view_display(const TriangleMesh& input, const DualGraph& input_graph, int target_faces) {
  const auto t0 = std::chrono::steady_clock::now();
  DecimationOptions o;
  o.target_faces = target_faces;
  o.decimator = Decimator::Auto;
  DecimationResult r = decimate(input, o);
  ViewDisplay d;
  d.decimator = r.meshoptimizer_faces > 0 ? (r.openmesh_pass ? "meshoptimizer, then openmesh" : "meshoptimizer")
                                          : "openmesh";
  d.mesh = std::move(r.mesh);
  d.graph = build_dual_graph(d.mesh);

  // Input node -> display node: the display face closest to the node's centroid.
  const SurfaceLocator locator(d.mesh);
  d.display_node_of_input_node.resize(input_graph.num_nodes());
  for (int u = 0; u < input_graph.num_nodes(); ++u) {
    d.display_node_of_input_node[u] = d.graph.node_of_face[locator.closest_face(input_graph.node_centroid[u])];
  }
  // Input arc -> display arc: the arc between the two sides' display faces when
  // they are adjacent; otherwise (both sides in one display face, or display
  // faces apart) the arc of either side's display face whose edge midpoint is
  // closest to the input edge's, so that a line of input edges stays a line.
  d.display_arc_of_input_arc.assign(input_graph.num_arcs(), -1);
  double mapped_length = 0, total_length = 0;
  for (int a = 0; a < input_graph.num_arcs(); ++a) {
    const int du = d.display_node_of_input_node[input_graph.arc_nodes[a][0]];
    const int dv = d.display_node_of_input_node[input_graph.arc_nodes[a][1]];
    total_length += input_graph.edge_length[a];
    int chosen = -1;
    if (du != dv) {
      for (int b : d.graph.arcs_of(du)) {
        if (d.graph.other_node(b, du) == dv) chosen = b;
      }
    }
    if (chosen < 0) {
      const Vec3 mid = edge_midpoint(input, input_graph.arc_vertices[a]);
      double best = std::numeric_limits<double>::infinity();
      for (int side : {du, dv}) {
        for (int b : d.graph.arcs_of(side)) {
          const double dist = (edge_midpoint(d.mesh, d.graph.arc_vertices[b]) - mid).squaredNorm();
          if (dist < best) best = dist, chosen = b;
        }
      }
    }
    d.display_arc_of_input_arc[a] = chosen;
    if (chosen >= 0) mapped_length += input_graph.edge_length[a];
  }
  d.carried_length_share = total_length > 0 ? mapped_length / total_length : 1.0;
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return d;
}

std::vector<double> carry_arc_values(const ViewDisplay& d, const std::vector<double>& input_arc_values) {
  if (input_arc_values.size() != d.display_arc_of_input_arc.size()) {
    throw InvalidArgumentError("carry_arc_values: expected one value per input arc");
  }
  std::vector<double> out(d.graph.num_arcs(), 0.0);
  for (size_t a = 0; a < input_arc_values.size(); ++a) {
    const int b = d.display_arc_of_input_arc[a];
    if (b >= 0) out[b] = std::max(out[b], input_arc_values[a]);
  }
  return out;
}

std::vector<int> carry_arcs(const ViewDisplay& d, const std::vector<int>& input_arcs) {
  std::vector<char> seen(d.graph.num_arcs(), 0);
  std::vector<int> out;
  for (int a : input_arcs) {
    if (a < 0 || a >= static_cast<int>(d.display_arc_of_input_arc.size())) {
      throw InvalidArgumentError("carry_arcs: input arc out of range");
    }
    const int b = d.display_arc_of_input_arc[a];
    if (b >= 0 && !seen[b]) seen[b] = 1, out.push_back(b);
  }
  return out;
}

std::vector<int> carry_face_labels(const ViewDisplay& d, const TriangleMesh& input, const DualGraph& input_graph,
                                   const std::vector<int>& labels) {
  if (static_cast<int>(labels.size()) != input.num_faces()) {
    throw InvalidArgumentError("carry_face_labels: expected one label per input face");
  }
  // (display node, label, area) of every input node, then the largest area per display node.
  struct Vote {
    int node, label;
    double area;
  };
  std::vector<Vote> votes;
  votes.reserve(input_graph.num_nodes());
  for (int u = 0; u < input_graph.num_nodes(); ++u) {
    votes.push_back({d.display_node_of_input_node[u], labels[input_graph.node_face[u]], input_graph.node_area[u]});
  }
  std::sort(votes.begin(), votes.end(),
            [](const Vote& a, const Vote& b) { return a.node != b.node ? a.node < b.node : a.label < b.label; });
  std::vector<int> node_label(d.graph.num_nodes(), std::numeric_limits<int>::min());
  for (size_t i = 0; i < votes.size();) {
    const int node = votes[i].node;
    double best_area = -1;
    while (i < votes.size() && votes[i].node == node) {
      const int label = votes[i].label;
      double area = 0;
      for (; i < votes.size() && votes[i].node == node && votes[i].label == label; ++i) area += votes[i].area;
      if (area > best_area) best_area = area, node_label[node] = label;  // ties: the smaller label
    }
  }
  // Display nodes no input face maps to: the label of the nearest labelled node (breadth-first).
  std::deque<int> queue;
  for (int v = 0; v < d.graph.num_nodes(); ++v) {
    if (node_label[v] != std::numeric_limits<int>::min()) queue.push_back(v);
  }
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    for (int w : d.graph.neighbors_of(v)) {
      if (node_label[w] == std::numeric_limits<int>::min()) node_label[w] = node_label[v], queue.push_back(w);
    }
  }
  std::vector<int> out(d.mesh.num_faces());
  for (int f = 0; f < d.mesh.num_faces(); ++f) {
    const int label = node_label[d.graph.node_of_face[f]];
    out[f] = label == std::numeric_limits<int>::min() ? labels[0] : label;  // a component without any input face
  }
  return out;
}

}  // namespace randcuts
