// The viewer page's display mesh for a large input: a browser orbits a few
// hundred thousand triangles smoothly but not millions (1M faces: a 30 MB page
// at about one frame per second in software WebGL), so the page draws a
// decimation of the input while every result stays computed on the input.
// Per-face data (segmentations) and per-edge data (partition function, cuts)
// are carried over through the display face closest to each input face's
// centroid: a display edge takes the largest value of the input edges between
// faces that map to its two sides, a display face the label covering most of
// the area of the input faces mapped to it.
#pragma once

#include "algorithms/graph/dual_graph.h"
#include "algorithms/mesh/mesh.h"

#include <string>
#include <vector>

namespace randcuts {

struct ViewDisplay {
  TriangleMesh mesh;   // the display mesh (its own vertices)
  DualGraph graph;     // its dual graph
  std::string decimator;
  std::vector<int> display_node_of_input_node;  // input dual-graph node -> display node (closest face)
  std::vector<int> display_arc_of_input_arc;    // -1: both sides map to one display face, or to non-adjacent ones
  double carried_length_share = 0;  // share of the input's interior edge length that maps onto display edges
  double seconds = 0;               // decimation + maps
};

// The display of `input` at `target_faces` faces (the working-mesh decimator,
// `auto`, so meshoptimizer above 100,000 faces). Throws InvalidArgumentError
// when target_faces < 4.
ViewDisplay make_view_display(const TriangleMesh& input, const DualGraph& input_graph, int target_faces);

// Per display arc: the largest value of the input arcs mapped onto it (0 where none).
std::vector<double> carry_arc_values(const ViewDisplay& display, const std::vector<double>& input_arc_values);

// The display arcs the input arcs map onto (each once, in order of first appearance).
std::vector<int> carry_arcs(const ViewDisplay& display, const std::vector<int>& input_arcs);

// Per display face: the label of the largest area of input faces mapped to it;
// a display face no input face maps to takes the label of the input face
// closest to its centroid (`input`'s faces, `labels` one per input face).
std::vector<int> carry_face_labels(const ViewDisplay& display, const TriangleMesh& input,
                                   const DualGraph& input_graph, const std::vector<int>& labels);

}  // namespace randcuts
