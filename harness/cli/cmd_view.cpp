// `randcuts view`: a result folder as one self-contained HTML page (paper
// §7.1's "interactive tool to explore a ranked set of consistent cuts").
// This file only gathers data; the page (viewer/src) presents it.
#include "algorithms/graph/dual_graph.h"
#include "algorithms/framework/errors.h"
#include "algorithms/framework/json_errors.h"
#include "algorithms/io/mesh_io.h"
#include "algorithms/segmentation/metrics.h"
#include "algorithms/framework/options.h"
#include "algorithms/io/outputs.h"
#include "algorithms/framework/registry.h"
#include "datasets/psb.h"
#include "harness/cli/cli.h"
#include "harness/cli/cli_common.h"
#include "harness/cli/stage_progress.h"
#include "harness/cli/view_display.h"
#include "harness/cli/view_page.h"
#include "harness/evaluation/evaluation.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>

namespace fs = std::filesystem;

namespace randcuts {

namespace {

constexpr const char* kDataMarker = "__RANDCUTS_VIEW_DATA__";

std::string base64(const void* data, size_t bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((bytes + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes; i += 3) {
    const uint32_t v = (uint32_t(p[i]) << 16) | (uint32_t(p[i + 1]) << 8) | p[i + 2];
    for (int s = 18; s >= 0; s -= 6) out += alphabet[(v >> s) & 63];
  }
  if (i < bytes) {
    uint32_t v = uint32_t(p[i]) << 16;
    if (i + 1 < bytes) v |= uint32_t(p[i + 1]) << 8;
    out += alphabet[(v >> 18) & 63];
    out += alphabet[(v >> 12) & 63];
    out += i + 1 < bytes ? alphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// A typed array for the page: {"dtype", "length", "base64"} (little-endian).
template <typename T>
Json typed_array(const std::vector<T>& v, const char* dtype) {
  static_assert(std::endian::native == std::endian::little, "the page reads little-endian arrays");
  return {{"dtype", dtype}, {"length", v.size()}, {"base64", base64(v.data(), v.size() * sizeof(T))}};
}

// What one result folder (or a single result file) holds.
struct ResultFiles {
  std::string root;                       // the folder
  std::vector<std::pair<std::string, Json>> metas;  // files with "command" (run.json, --meta files)
  std::string cuts_path;
  Json cuts_doc;
  std::vector<std::string> partition_csvs;
  std::vector<std::string> segs;
  std::string eval_json;
};

bool has_extension(const fs::path& p, const char* ext) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e == ext;
}

bool is_partition_csv(const std::string& path) {
  const std::string text = read_file(path);
  return text.rfind("v0,v1,value", 0) == 0;
}

void scan_file(const fs::path& p, ResultFiles& r, bool explicit_file) {
  const std::string path = p.string();
  if (has_extension(p, ".json")) {
    Json j;
    try {
      j = Json::parse(read_file(path));
    } catch (const Json::exception& e) {
      if (explicit_file) throw FormatError(path + ": not valid JSON (" + json_error_text(e.what()) + ")");
      std::cerr << "randcuts: warning: " << path << ": not valid JSON, ignored\n";
      return;
    }
    if (!j.is_object()) return;
    if (j.value("command", "") == "eval") {
      r.eval_json = path;
    } else if (j.contains("cuts") && j["cuts"].is_array()) {
      if (r.cuts_path.empty()) {
        r.cuts_path = path;
        r.cuts_doc = j;
      }
      if (j.contains("command")) r.metas.emplace_back(path, j);
    } else if (j.contains("command")) {
      r.metas.emplace_back(path, j);
    }
  } else if (has_extension(p, ".csv")) {
    if (is_partition_csv(path)) r.partition_csvs.push_back(path);
    else if (explicit_file) throw FormatError(path + ": not a partition-function CSV (header v0,v1,value)");
  } else if (has_extension(p, ".seg")) {
    r.segs.push_back(path);
  } else if (explicit_file) {
    throw FormatError(path + ": not a result file (expected a folder, .json, .csv or .seg)");
  }
}

ResultFiles scan_results(const std::string& path) {
  ResultFiles r;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    r.root = path;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(path, ec)) {
      if (entry.is_regular_file()) files.push_back(entry.path());
    }
    if (ec) throw IoError(path + ": cannot list folder (" + ec.message() + ")");
    std::sort(files.begin(), files.end());
    for (const auto& f : files) scan_file(f, r, false);
  } else if (fs::exists(path, ec)) {
    r.root = fs::path(path).parent_path().string();
    if (r.root.empty()) r.root = ".";
    scan_file(path, r, true);
  } else {
    throw IoError(path + ": no such file or folder");
  }
  // The names `run` writes come first.
  auto prefer = [](std::vector<std::string>& v, const std::string& name) {
    std::stable_partition(v.begin(), v.end(), [&](const std::string& p) { return fs::path(p).filename() == name; });
  };
  prefer(r.partition_csvs, "partition.csv");
  prefer(r.segs, "segmentation.seg");
  std::stable_partition(r.metas.begin(), r.metas.end(),
                        [](const auto& m) { return m.second.value("command", "") == "run"; });
  return r;
}

struct RecordedInput {
  std::string path, sha256;
};

std::optional<RecordedInput> recorded_input(const ResultFiles& r) {
  auto from = [](const Json& j) -> std::optional<RecordedInput> {
    if (!j.contains("input") || !j["input"].is_object() || !j["input"].contains("path")) return std::nullopt;
    return RecordedInput{j["input"].value("path", ""), j["input"].value("sha256", "")};
  };
  for (const auto& [path, j] : r.metas) {
    if (auto in = from(j)) return in;
  }
  if (!r.cuts_path.empty()) return from(r.cuts_doc);
  return std::nullopt;
}

// The recorded mesh path as given, relative to the results, or by name beside them.
std::string locate_mesh(const RecordedInput& in, const std::string& root) {
  std::error_code ec;
  for (const fs::path& candidate : {fs::path(in.path), fs::path(root) / in.path, fs::path(root) / fs::path(in.path).filename()}) {
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  }
  return "";
}

struct ViewMesh {
  std::string path, sha256;
  TriangleMesh mesh;
  DualGraph graph;
  std::optional<ViewDisplay> display;  // the page draws this decimation (see view_display.h)
};

ViewMesh load_view_mesh(const std::string& path, const std::string& expected_sha256, int display_faces) {
  ViewMesh m;
  m.path = path;
  const std::string buffer = read_file(path);
  m.sha256 = sha256_hex(buffer);
  if (!expected_sha256.empty() && expected_sha256 != m.sha256) {
    std::cerr << "randcuts: warning: " << path << " differs from the mesh the results were computed on (SHA-256 "
              << m.sha256.substr(0, 12) << " vs " << expected_sha256.substr(0, 12) << ")\n";
  }
  m.mesh = read_mesh_from_buffer(buffer, format_from_extension(path), path);
  m.graph = build_dual_graph(m.mesh);
  if (display_faces > 0 && m.mesh.num_faces() > display_faces) m.display = make_view_display(m.mesh, m.graph, display_faces);
  return m;
}

// The mesh the page draws and its dual graph: the display decimation, or the input.
const TriangleMesh& drawn_mesh(const ViewMesh& m) { return m.display ? m.display->mesh : m.mesh; }
const DualGraph& drawn_graph(const ViewMesh& m) { return m.display ? m.display->graph : m.graph; }

Json mesh_data(const ViewMesh& m) {
  const TriangleMesh& mesh = drawn_mesh(m);
  std::vector<float> positions;
  positions.reserve(mesh.vertices.size() * 3);
  for (const auto& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(v[k]));
  }
  std::vector<uint32_t> indices;
  indices.reserve(mesh.faces.size() * 3);
  for (const auto& f : mesh.faces) {
    for (int k = 0; k < 3; ++k) indices.push_back(static_cast<uint32_t>(f[k]));
  }
  Json display = nullptr;
  if (m.display) {
    display = {{"faces", mesh.num_faces()},
               {"vertices", mesh.num_vertices()},
               {"input_faces", m.mesh.num_faces()},
               {"input_vertices", m.mesh.num_vertices()},
               {"input_interior_edges", m.graph.num_arcs()},
               {"decimator", m.display->decimator},
               {"carried_length_share", m.display->carried_length_share},
               {"seconds", m.display->seconds}};
  }
  return {{"path", m.path},
          {"name", fs::path(m.path).filename().string()},
          {"sha256", m.sha256},
          {"vertices", mesh.num_vertices()},
          {"faces", mesh.num_faces()},
          {"interior_edges", drawn_graph(m).num_arcs()},
          {"display", display},
          {"positions", typed_array(positions, "float32")},
          {"indices", typed_array(indices, "uint32")}};
}

// Edges with a non-zero value (the others are never drawn).
Json partition_data(const ViewMesh& m, const std::string& csv) {
  std::vector<double> values = read_partition_csv(csv, m.graph);
  if (m.display) values = carry_arc_values(*m.display, values);
  const DualGraph& graph = drawn_graph(m);
  std::vector<uint32_t> edges;
  std::vector<float> shown;
  double max_value = 0;
  for (int a = 0; a < graph.num_arcs(); ++a) {
    if (!(values[a] > 0)) continue;
    edges.push_back(static_cast<uint32_t>(graph.arc_vertices[a][0]));
    edges.push_back(static_cast<uint32_t>(graph.arc_vertices[a][1]));
    shown.push_back(static_cast<float>(values[a]));
    max_value = std::max(max_value, values[a]);
  }
  return {{"source", csv},
          {"edges", typed_array(edges, "uint32")},
          {"values", typed_array(shown, "float32")},
          {"nonzero_edges", shown.size()},
          {"interior_edges", graph.num_arcs()},
          {"max", max_value}};
}

// Input arc of each input edge (v0 < v1), for carrying cuts given as vertex pairs.
class ArcOfEdge {
 public:
  explicit ArcOfEdge(const DualGraph& g) {
    keys_.reserve(g.num_arcs());
    for (int a = 0; a < g.num_arcs(); ++a) keys_.emplace_back(key(g.arc_vertices[a][0], g.arc_vertices[a][1]), a);
    std::sort(keys_.begin(), keys_.end());
  }
  int operator()(long long v0, long long v1) const {  // -1: not an interior edge
    const uint64_t k = key(std::min(v0, v1), std::max(v0, v1));
    const auto it = std::lower_bound(keys_.begin(), keys_.end(), std::make_pair(k, -1));
    return it != keys_.end() && it->first == k ? it->second : -1;
  }

 private:
  static uint64_t key(long long a, long long b) { return (static_cast<uint64_t>(a) << 32) | static_cast<uint64_t>(b); }
  std::vector<std::pair<uint64_t, int>> keys_;
};

Json cuts_data(const ViewMesh& m, const std::string& path, const Json& doc) {
  Json list = Json::array();
  const int nv = m.mesh.num_vertices();
  std::optional<ArcOfEdge> arc_of_edge;
  if (m.display) arc_of_edge.emplace(m.graph);
  for (const Json& c : doc["cuts"]) {
    std::vector<uint32_t> edges;
    if (c.contains("edges")) {
      for (const Json& e : c["edges"]) {
        if (!e.is_array() || e.size() != 2) throw FormatError(path + ": a cut edge is not a [v0, v1] pair");
        for (int k = 0; k < 2; ++k) {
          const long long v = e[k].get<long long>();
          if (v < 0 || v >= nv) {
            throw FormatError(path + ": cut " + std::to_string(c.value("rank", 0)) + " refers to vertex " +
                              std::to_string(v) + " but the mesh has " + std::to_string(nv) + " vertices");
          }
          edges.push_back(static_cast<uint32_t>(v));
        }
      }
    }
    if (m.display) {  // carried over: the display edges the cut's input edges map to
      std::vector<int> arcs;
      for (size_t i = 0; i + 1 < edges.size(); i += 2) {
        const int a = (*arc_of_edge)(edges[i], edges[i + 1]);
        if (a >= 0) arcs.push_back(a);
      }
      edges.clear();
      for (int b : carry_arcs(*m.display, arcs)) {
        edges.push_back(static_cast<uint32_t>(m.display->graph.arc_vertices[b][0]));
        edges.push_back(static_cast<uint32_t>(m.display->graph.arc_vertices[b][1]));
      }
    }
    Json item = c;
    item.erase("edges");
    item["edges"] = typed_array(edges, "uint32");
    list.push_back(item);
  }
  return list;
}

Json segmentation_data(const ViewMesh& m, const std::vector<int>& labels, const std::string& source) {
  std::set<int> distinct(labels.begin(), labels.end());
  const std::vector<int> drawn = m.display ? carry_face_labels(*m.display, m.mesh, m.graph, labels) : labels;
  std::vector<int32_t> l(drawn.begin(), drawn.end());
  return {{"source", source}, {"segments", distinct.size()}, {"labels", typed_array(l, "int32")}};
}

Json panel(const std::string& name, const std::string& kind, const std::string& source) {
  return {{"name", name}, {"kind", kind}, {"source", source}, {"meta", nullptr}, {"partition", nullptr},
          {"cuts", Json::array()}, {"segmentation", nullptr}, {"metrics", nullptr}};
}

std::string method_name(const Json& meta) {
  if (meta.contains("method") && meta["method"].is_object()) return meta["method"].value("name", "");
  return "";
}

// A panel from a run / partition / cuts / segment folder.
Json result_panel(const ResultFiles& r, const ViewMesh& m, const std::string& source,
                  std::vector<std::vector<int>>& labels_out) {
  Json meta = Json::object();
  for (const auto& [path, j] : r.metas) {
    Json copy = j;
    copy.erase("cuts");
    meta[fs::path(path).filename().string()] = copy;
  }
  if (!r.cuts_path.empty() && !meta.contains(fs::path(r.cuts_path).filename().string())) {
    Json copy = r.cuts_doc;
    copy.erase("cuts");
    meta[fs::path(r.cuts_path).filename().string()] = copy;
  }
  std::string method;
  for (const auto& [path, j] : r.metas) {
    if (method.empty()) method = method_name(j);
  }
  if (method.empty() && !r.cuts_path.empty()) method = method_name(r.cuts_doc);
  const std::string folder = fs::path(source).filename().string();
  Json p = panel(method.empty() ? folder : method + " (" + folder + ")", "result", source);
  p["meta"] = meta;
  if (!r.partition_csvs.empty()) p["partition"] = partition_data(m, r.partition_csvs.front());
  if (!r.cuts_path.empty()) p["cuts"] = cuts_data(m, r.cuts_path, r.cuts_doc);
  if (!r.segs.empty()) {
    labels_out.push_back(read_seg(r.segs.front(), m.mesh.num_faces()));
    p["segmentation"] = segmentation_data(m, labels_out.back(), r.segs.front());
  } else {
    labels_out.emplace_back();
  }
  return p;
}

struct EvalSelection {
  std::string root;                  // eval folder
  Json meta;                         // eval.json
  std::string dataset_root;
  std::optional<Dataset> dataset;
  GroundTruthOptions ground_truth;   // the protocol the eval used
  std::string model;
};

std::string first_evaluated_model(const std::string& root, const Json& meta) {
  std::vector<std::string> names;
  for (const Json& row : meta.value("rows", Json::array())) {
    const fs::path dir = fs::path(root) / "results" / row.get<std::string>();
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
    }
  }
  if (names.empty()) throw FormatError(root + ": the eval folder has no finished model (results/<label>/<name>.json)");
  return *std::min_element(names.begin(), names.end(), model_name_less);
}

std::optional<ModelResult> eval_row(const std::string& root, const std::string& row, const std::string& name) {
  const fs::path p = fs::path(root) / "results" / row / (name + ".json");
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return std::nullopt;
  return model_result_from_json(Json::parse(read_file(p.string())));
}

// The data set an eval folder was made from, with the protocol it used (an
// eval.json without a format is from a PSB-only release).
void load_eval_dataset(EvalSelection& e) {
  const Json d = e.meta.value("dataset", Json::object());
  e.dataset_root = d.value("root", "");
  if (d.contains("protocol")) e.ground_truth.protocol = parse_label_protocol(d["protocol"].get<std::string>());
  e.ground_truth.min_piece_faces = d.value("min_piece_faces", e.ground_truth.min_piece_faces);
  std::error_code ec;
  if (!e.dataset_root.empty() && fs::exists(e.dataset_root, ec)) e.dataset = load_dataset(e.dataset_root, d.value("format", "psb"));
}

Json eval_metrics(const ModelResult& r) {
  return {{"against", std::to_string(r.human_segmentations) + " human segmentations (benchmark definitions)"},
          {"values", metrics_to_json(r.metrics)},
          {"segments", r.segments},
          {"target_segments", r.target_segments},
          {"seconds", r.seconds}};
}

}  // namespace

std::string viewer_template_path() {
  std::error_code ec;
  if (const char* p = std::getenv("RANDCUTS_VIEWER_TEMPLATE"); p && *p) return p;
  for (const char* candidate : {RANDCUTS_VIEWER_TEMPLATE_BUILD, RANDCUTS_VIEWER_TEMPLATE_INSTALLED}) {
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  return "";
}

std::string view_page(const Json& data) {
  const std::string path = viewer_template_path();
  if (path.empty()) {
    throw IoError(std::string(RANDCUTS_VIEWER_TEMPLATE_BUILD) +
                  ": the viewer page was not built (it needs Node.js and npm: run scripts/demo.sh or "
                  "`npm ci` in viewer/, then rebuild)");
  }
  std::string page = read_file(path);
  const size_t at = page.find(kDataMarker);
  if (at == std::string::npos) throw FormatError(path + ": not a randcuts viewer template (no data marker)");
  // '<' only occurs inside JSON strings; escaped, no "</script>" can end the data early.
  std::string json = data.dump();
  std::string escaped;
  escaped.reserve(json.size() + 64);
  for (char c : json) {
    if (c == '<') escaped += "\\u003c";
    else escaped += c;
  }
  page.replace(at, std::char_traits<char>::length(kDataMarker), escaped);
  return page;
}

std::string default_view_path(const ViewOptions& o, const Json& data) {
  std::error_code ec;
  const fs::path results(o.results);
  const fs::path dir = fs::is_directory(results, ec) ? results : results.parent_path();
  if (data.contains("eval_model")) {
    const Json& m = data["eval_model"];
    return (dir / ("view-" + (m.is_string() ? m.get<std::string>() : m.dump()) + ".html")).string();
  }
  return (dir / "view.html").string();
}

Json gather_view_data(const ViewOptions& o, const Registry& registry) {
  const ResultFiles main = scan_results(o.results);
  Json panels = Json::array();
  std::vector<std::vector<int>> labels;  // per panel (empty = no segmentation)
  std::optional<ViewMesh> mesh;
  std::string title = o.title;
  std::string eval_model;

  if (!main.eval_json.empty()) {
    // An eval folder: one model, its segmentations by every method, a ground truth.
    std::error_code ec;
    EvalSelection e;
    e.root = main.root;
    e.meta = Json::parse(read_file(main.eval_json));
    e.model = !o.model.empty() ? o.model : first_evaluated_model(e.root, e.meta);
    eval_model = e.model;
    load_eval_dataset(e);
    const DatasetModel* model = e.dataset ? e.dataset->find(e.model) : nullptr;
    const bool psb = !e.dataset || e.dataset->format == "psb";
    std::string mesh_path = o.mesh;
    if (mesh_path.empty()) {
      if (!model) {
        throw IoError(main.eval_json + ": the data set '" + e.dataset_root + "' with model " + e.model +
                      " is not available; give the mesh with --mesh");
      }
      mesh_path = model->mesh_path;
    }
    mesh.emplace(load_view_mesh(mesh_path, "", o.display_faces));
    if (title.empty()) {
      title = (psb ? std::string("PSB") : e.dataset->name) + " model " + e.model +
              (model && model->category != e.dataset->name ? " (" + model->category + ")" : "");
    }
    std::vector<std::string> rows = o.methods;
    if (rows.empty()) {
      for (const Json& r : e.meta.value("rows", Json::array())) rows.push_back(r.get<std::string>());
    }
    bool ground_truth_shown = false;
    for (const std::string& row : rows) {
      if (row == "None" || row == "Every") continue;
      const std::optional<ModelResult> result = eval_row(e.root, row, e.model);
      if (row == "Human") {
        if (!model || model->ground_truths.empty()) continue;
        ground_truth_shown = true;
        const std::string& file = model->ground_truths.front();
        const std::string n = std::to_string(model->ground_truths.size());
        Json p = panel(psb ? "Human (segmentation 0 of " + n + ")"
                           : "Ground truth (" + (model->ground_truths.size() > 1 ? "file 0 of " + n + ", " : "") +
                                 to_string(e.ground_truth.protocol) + ")",
                       "human", file);
        labels.push_back(psb ? read_seg(file, mesh->mesh.num_faces()) : read_ground_truth(file, mesh->mesh, e.ground_truth));
        p["segmentation"] = segmentation_data(*mesh, labels.back(), file);
        if (result) {
          Json m = eval_metrics(*result);
          m["against"] = "the other " + std::string(psb ? "human segmentations" : "ground truths") +
                         " (each against the others, benchmark definitions)";
          p["metrics"] = m;
        }
        panels.push_back(p);
        continue;
      }
      const fs::path seg = fs::path(e.root) / "seg" / row / (e.model + ".seg");
      if (!fs::is_regular_file(seg, ec)) {
        if (!o.methods.empty()) throw IoError(seg.string() + ": no segmentation of model " + e.model + " by '" + row + "'");
        continue;
      }
      Json p = panel(row, "eval", seg.string());
      labels.push_back(read_seg(seg.string(), mesh->mesh.num_faces()));
      p["segmentation"] = segmentation_data(*mesh, labels.back(), seg.string());
      if (result) p["metrics"] = eval_metrics(*result);
      Json meta = Json::object();
      meta["eval.json"] = e.meta;
      if (result) meta["result"] = result->details;
      p["meta"] = meta;
      panels.push_back(p);
    }
    // A model with one ground truth has no Human row; its ground truth is shown all the same.
    const bool wants_ground_truth = o.methods.empty() || std::find(o.methods.begin(), o.methods.end(), "Human") != o.methods.end();
    if (!ground_truth_shown && wants_ground_truth && model && !model->ground_truths.empty() && !psb) {
      const std::string& file = model->ground_truths.front();
      Json p = panel("Ground truth (" + to_string(e.ground_truth.protocol) + ")", "human", file);
      labels.push_back(read_ground_truth(file, mesh->mesh, e.ground_truth));
      p["segmentation"] = segmentation_data(*mesh, labels.back(), file);
      panels.push_back(p);
    }
    const bool any_method = std::any_of(panels.begin(), panels.end(), [](const Json& p) { return p["kind"] == "eval"; });
    if (!any_method) throw IoError(e.root + ": no segmentation of model " + e.model + " in seg/<label>/");
  } else {
    std::string mesh_path = o.mesh, sha;
    const std::optional<RecordedInput> in = recorded_input(main);
    if (mesh_path.empty()) {
      if (!in) throw IoError(o.results + ": no metadata names the mesh (run.json, cuts.json or --meta); give it with --mesh");
      mesh_path = locate_mesh(*in, main.root);
      if (mesh_path.empty()) throw IoError(in->path + ": the mesh of " + o.results + " was not found; give it with --mesh");
      sha = in->sha256;
    } else if (in) {
      sha = in->sha256;
    }
    mesh.emplace(load_view_mesh(mesh_path, sha, o.display_faces));
    if (main.partition_csvs.empty() && main.cuts_path.empty() && main.segs.empty()) {
      throw IoError(o.results + ": no result files (partition CSV, cuts JSON or .seg)");
    }
    panels.push_back(result_panel(main, *mesh, o.results, labels));
    for (size_t i = 1; i < main.segs.size(); ++i) {  // further .seg files beside the main one
      Json p = panel(fs::path(main.segs[i]).filename().string(), "segmentation", main.segs[i]);
      labels.push_back(read_seg(main.segs[i], mesh->mesh.num_faces()));
      p["segmentation"] = segmentation_data(*mesh, labels.back(), main.segs[i]);
      panels.push_back(p);
    }
    if (!o.compare.empty()) {
      const ResultFiles other = scan_results(o.compare);
      if (!other.eval_json.empty()) throw InvalidArgumentError("--compare takes a run/partition/cuts/segment folder, not an eval folder");
      if (const auto oin = recorded_input(other); oin && !oin->sha256.empty() && oin->sha256 != mesh->sha256) {
        std::cerr << "randcuts: warning: " << o.compare << " was computed on a different mesh file (" << oin->path
                  << "); shown on " << mesh->path << "\n";
      }
      panels.push_back(result_panel(other, *mesh, o.compare, labels));
    }
    if (title.empty()) title = fs::path(mesh->path).filename().string();
  }
  for (const std::string& s : o.segs) {
    Json p = panel(fs::path(s).filename().string(), "segmentation", s);
    labels.push_back(read_seg(s, mesh->mesh.num_faces()));
    p["segmentation"] = segmentation_data(*mesh, labels.back(), s);
    panels.push_back(p);
  }
  // Each further panel's segmentation against the first panel's, when both exist
  // (the first evaluated with the other as reference).
  if (!labels.empty() && !labels.front().empty()) {
    const MetricMesh metric_mesh(mesh->mesh);
    for (size_t i = 1; i < panels.size(); ++i) {
      if (labels[i].empty()) continue;
      panels[i]["metrics_vs_first"] = {
          {"against", "'" + panels[0]["name"].get<std::string>() + "' evaluated against this segmentation"},
          {"values", metrics_to_json(compare_segmentations(metric_mesh, labels.front(), labels[i]))}};
    }
  }

  Json data;
  data["format"] = "randcuts-view";
  data["version"] = 1;
  data["title"] = title;
  if (!eval_model.empty()) data["eval_model"] = model_id_json(eval_model);
  data["provenance"] = provenance_json(command_line(), registry);
  data["mesh"] = mesh_data(*mesh);
  data["panels"] = panels;
  return data;
}

void add_display_faces_option(CLI::App& command, int& display_faces) {
  command
      .add_option("--display-faces", display_faces,
                  "the page draws a decimation of a mesh with more faces than this, with the partition function, "
                  "cuts and segmentations carried over (0 = always the full mesh)")
      ->capture_default_str()
      ->check([](const std::string& s) {
        char* end = nullptr;
        const long long v = std::strtoll(s.c_str(), &end, 10);
        return end != s.c_str() && *end == '\0' && (v == 0 || v >= 4) ? std::string()
                                                                      : std::string("must be 0 or at least 4");
      });
}

void add_view_command(CLI::App& app, Registry& registry) {
  struct Args {
    ViewOptions view;
    std::string output, methods;
    bool json = false, quiet = false;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "view", "one self-contained HTML page to explore a result: partition function, ranked cuts, segmentations");
  cmd->add_option("results", a->view.results, "result folder of run/partition/cuts/segment/eval (or one file of it)")
      ->required();
  cmd->add_option("-o,--output", a->output, "the page (default: <folder>/view.html; eval: view-<model>.html)");
  cmd->add_option("--mesh", a->view.mesh, "the mesh (default: the input named in the results' metadata)");
  cmd->add_option("--compare", a->view.compare, "a second result folder on the same mesh, shown side by side");
  cmd->add_option("--seg", a->view.segs, "another segmentation of the mesh to compare (repeatable), e.g. a human one")
      ->allow_extra_args(false);
  cmd->add_option("--model", a->view.model, "eval folder: the model's name or id (default: the first evaluated)");
  cmd->add_option("--methods", a->methods, "eval folder: the rows to show, comma-separated (default: all, then Human)");
  cmd->add_option("--title", a->view.title, "page title (default: the mesh's file name)");
  add_display_faces_option(*cmd, a->view.display_faces);
  cmd->add_flag("--json", a->json, "print the page's data (JSON) on stdout instead of writing the page");
  add_quiet_option(*cmd, a->quiet);
  cmd->callback([a, &registry] {
    StageProgress progress("view", a->quiet);
    ViewOptions o = a->view;
    if (!a->methods.empty()) o.methods = split_list(a->methods);
    progress.stage("reading " + o.results);
    const Json data = gather_view_data(o, registry);
    if (a->json) {
      progress.done();
      std::cout << data.dump() << "\n";
      return;
    }
    const std::string out = a->output.empty() ? default_view_path(o, data) : a->output;
    progress.stage("writing " + out);
    write_file_atomic(out, view_page(data));
    progress.done();
    int cuts = 0;
    for (const Json& p : data["panels"]) cuts += static_cast<int>(p["cuts"].size());
    const Json& display = data["mesh"]["display"];
    std::cerr << "view: " << data["panels"].size() << " panel(s), "
              << (display.is_object() ? with_commas(display["input_faces"].get<int>()) + " faces drawn as a " +
                                            with_commas(data["mesh"]["faces"].get<int>()) + "-face decimation"
                                      : with_commas(data["mesh"]["faces"].get<int>()) + " faces")
              << ", " << cuts << " cuts\n";
    print_outputs({{"viewer page", out}});
  });
}

}  // namespace randcuts
