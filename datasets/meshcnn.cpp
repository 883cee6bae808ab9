#include "datasets/meshcnn.h"

#include "algorithms/framework/errors.h"
#include "algorithms/io/files.h"
#include "datasets/psb.h"

#include <algorithm>
#include <charconv>
#include <deque>
#include <filesystem>
#include <unordered_map>
#include <unordered_set>

namespace randcuts {

namespace {
uint64_t pair_key(int a, int b) { return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b); }
uint64_t edge_key(int a, int b) { return a < b ? pair_key(a, b) : pair_key(b, a); }

// MeshCNN's test: |cross(v1 - v0, v2 - v1)| == 0, evaluated as numpy does.
bool zero_area(const TriangleMesh& mesh, const Triangle& t) {
  const Vec3 n = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[1]]);
  return n.x() * n.x() + n.y() * n.y() + n.z() * n.z() == 0.0;
}
}  // namespace

MeshcnnEdges meshcnn_edges(const TriangleMesh& mesh, const std::string& name) {
  if (mesh.num_input_polygons != mesh.num_faces()) {
    throw InvalidMeshError(name + ": has polygons with more than 3 vertices; MeshCNN's edge labels need a triangle mesh");
  }
  MeshcnnEdges out;
  const int nf = mesh.num_faces();
  out.kept.assign(nf, 0);
  std::unordered_set<uint64_t> directed;
  directed.reserve(3 * static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    const Triangle& t = mesh.faces[f];
    if (zero_area(mesh, t)) {
      ++out.dropped_zero_area;
      continue;
    }
    bool repeats = false;
    for (int i = 0; i < 3; ++i) repeats = repeats || directed.count(pair_key(t[i], t[(i + 1) % 3])) > 0;
    if (repeats) {
      ++out.dropped_repeated_edge;
      continue;
    }
    for (int i = 0; i < 3; ++i) directed.insert(pair_key(t[i], t[(i + 1) % 3]));
    out.kept[f] = 1;
  }
  std::unordered_map<uint64_t, int> index;
  index.reserve(3 * static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    if (!out.kept[f]) continue;
    const Triangle& t = mesh.faces[f];
    for (int i = 0; i < 3; ++i) {
      const int a = t[i], b = t[(i + 1) % 3];
      if (index.emplace(edge_key(a, b), static_cast<int>(out.edges.size())).second) {
        out.edges.push_back({std::min(a, b), std::max(a, b)});
      }
    }
  }
  out.face_edges.resize(nf);
  for (int f = 0; f < nf; ++f) {
    const Triangle& t = mesh.faces[f];
    for (int i = 0; i < 3; ++i) {
      const auto it = index.find(edge_key(t[i], t[(i + 1) % 3]));
      out.face_edges[f][i] = it == index.end() ? -1 : it->second;
    }
  }
  return out;
}

std::vector<int> read_edge_labels(const std::string& path, int num_edges) {
  return parse_edge_labels(read_file(path), path, num_edges);
}

std::vector<int> parse_edge_labels(std::string_view text, const std::string& path, int num_edges) {
  const std::vector<int> labels = parse_label_lines(text, path, "integer edge label", std::max(num_edges, 0));
  if (static_cast<int>(labels.size()) != num_edges) {
    throw FormatError(path + ": has " + with_commas(static_cast<long long>(labels.size())) +
                      " edge labels but the mesh has " + with_commas(num_edges) +
                      " edges in MeshCNN's order");
  }
  return labels;
}

std::vector<int> edge_labels_to_faces(const TriangleMesh& mesh, const MeshcnnEdges& edges,
                                      const std::vector<int>& edge_labels, const std::string& name) {
  const int nf = mesh.num_faces();
  std::vector<int> labels(nf, -1);
  for (int f = 0; f < nf; ++f) {
    std::array<int, 3> votes{};
    int n = 0;
    for (int e : edges.face_edges[f]) {
      if (e >= 0) votes[n++] = edge_labels[e];
    }
    int best = -1, best_count = 0;
    for (int i = 0; i < n; ++i) {
      const int count = static_cast<int>(std::count(votes.begin(), votes.begin() + n, votes[i]));
      if (count > best_count || (count == best_count && votes[i] < best)) {
        best = votes[i];
        best_count = count;
      }
    }
    labels[f] = best;
  }
  // Faces without a labelled side: breadth-first from labelled faces across shared edges.
  if (std::find(labels.begin(), labels.end(), -1) != labels.end()) {
    std::unordered_map<uint64_t, std::vector<int>> faces_of_edge;
    for (int f = 0; f < nf; ++f) {
      const Triangle& t = mesh.faces[f];
      for (int i = 0; i < 3; ++i) faces_of_edge[edge_key(t[i], t[(i + 1) % 3])].push_back(f);
    }
    std::deque<int> queue;
    for (int f = 0; f < nf; ++f) if (labels[f] >= 0) queue.push_back(f);
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      const Triangle& t = mesh.faces[f];
      for (int i = 0; i < 3; ++i) {
        for (int g : faces_of_edge[edge_key(t[i], t[(i + 1) % 3])]) {
          if (labels[g] < 0) {
            labels[g] = labels[f];
            queue.push_back(g);
          }
        }
      }
    }
    const auto missing = std::count(labels.begin(), labels.end(), -1);
    if (missing > 0) {
      const int first = static_cast<int>(std::find(labels.begin(), labels.end(), -1) - labels.begin());
      throw InvalidMeshError(name + ": face " + std::to_string(first) + " and " + std::to_string(missing - 1) +
                             " others carry no edge label (MeshCNN's loader dropped them) and touch no labelled face");
    }
  }
  return labels;
}

}  // namespace randcuts

namespace randcuts {

Dataset load_meshcnn_set(const std::string& root_arg) {
  namespace fs = std::filesystem;
  const fs::path root(root_arg);
  std::error_code ec;
  if (!fs::is_directory(root / "seg", ec)) throw IoError(root_arg + ": not a MeshCNN set (no seg/ folder)");
  Dataset ds;
  ds.root = root.string();
  ds.format = "meshcnn";
  ds.name = fs::path(root_arg).lexically_normal().filename().string();
  if (ds.name.empty()) ds.name = fs::path(root_arg).lexically_normal().parent_path().filename().string();
  for (const char* split : {"train", "test"}) {
    const fs::path dir = root / split;
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      std::string ext = entry.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (ext != ".obj") {
        ds.skipped.push_back(entry.path().string() + ": not an .obj mesh");
        continue;
      }
      DatasetModel m;
      m.name = entry.path().stem().string();
      m.seed_key = model_seed_key(m.name);
      m.category = ds.name;
      m.split = split;
      m.mesh_path = entry.path().string();
      const fs::path labels = root / "seg" / (m.name + ".eseg");
      if (!fs::is_regular_file(labels, ec)) {
        throw IoError(m.mesh_path + ": no edge labels " + labels.string());
      }
      m.ground_truths.push_back(labels.string());
      if (ds.find(m.name)) throw FormatError(m.mesh_path + ": model " + m.name + " is in both train/ and test/");
      ds.models.push_back(std::move(m));
    }
  }
  if (ds.models.empty()) throw IoError(root_arg + ": no meshes in train/ or test/ (a MeshCNN set has train/NAME.obj, test/NAME.obj and seg/NAME.eseg)");
  std::sort(ds.models.begin(), ds.models.end(),
            [](const DatasetModel& a, const DatasetModel& b) { return model_name_less(a.name, b.name); });
  return ds;
}

}  // namespace randcuts
