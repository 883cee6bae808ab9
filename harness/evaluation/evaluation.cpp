#include "harness/evaluation/evaluation.h"

#include "algorithms/framework/errors.h"
#include "algorithms/io/mesh_io.h"
#include "algorithms/framework/options.h"
#include "algorithms/framework/progress.h"
#include "algorithms/sampling/segmenter.h"
#include "datasets/synthetic_shapes.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <set>

namespace randcuts {

std::string to_string(ReferenceRow row) {
  switch (row) {
    case ReferenceRow::Human: return "Human";
    case ReferenceRow::None: return "None";
    case ReferenceRow::Every: return "Every";
  }
  return "?";
}

LoadedModel load_model(const Dataset& dataset, const DatasetModel& model, const GroundTruthOptions& options) {
  LoadedModel out;
  out.model = model;
  out.mesh = read_mesh(model.mesh_path);
  out.graph = build_dual_graph(out.mesh);
  for (const auto& path : model.ground_truths) {
    out.humans.push_back(dataset.format == "psb" ? read_seg(path, out.mesh.num_faces())
                                                 : read_ground_truth(path, out.mesh, options));
  }
  if (out.humans.empty()) throw IoError(model.mesh_path + ": model has no ground-truth segmentation");
  return out;
}

LoadedModel load_model(const PsbModel& model) {
  Dataset ds;
  ds.format = "psb";
  return load_model(ds, psb_dataset_model(model));
}

double mean_reference_segments(const LoadedModel& m) {
  double total = 0;
  for (const auto& h : m.humans) total += count_labels(h);
  return total / static_cast<double>(m.humans.size());
}

namespace {
ModelResult base_result(const LoadedModel& m, const std::string& label) {
  ModelResult r;
  r.id = m.model.name;
  r.category = m.model.category;
  r.method = label;
  r.faces = m.mesh.num_faces();
  r.human_segmentations = static_cast<int>(m.humans.size());
  r.human_mean_segments = mean_reference_segments(m);
  return r;
}
}  // namespace

ModelResult evaluate_reference(const LoadedModel& m, ReferenceRow row) {
  ModelResult r = base_result(m, to_string(row));
  const MetricMesh metric_mesh(m.mesh);
  switch (row) {
    case ReferenceRow::Human:
      if (m.humans.size() < 2) throw InvalidArgumentError("model " + r.id + " has one ground-truth segmentation");
      r.metrics = human_consistency(metric_mesh, m.humans);
      r.segments = static_cast<int>(std::lround(r.human_mean_segments));
      break;
    case ReferenceRow::None:
      r.metrics = average_against(metric_mesh, std::vector<int>(m.mesh.num_faces(), 0), m.humans);
      r.segments = 1;
      break;
    case ReferenceRow::Every: {
      std::vector<int> every(m.mesh.num_faces());
      for (int f = 0; f < m.mesh.num_faces(); ++f) every[f] = f;
      r.metrics = average_against(metric_mesh, every, m.humans);
      r.segments = m.mesh.num_faces();
      break;
    }
  }
  return r;
}

namespace {
// Per input face, the most frequent label of its `children` consecutive sub-faces (ties: the smallest).
std::vector<int> majority_of_children(const std::vector<int>& fine, int children) {
  std::vector<int> out(fine.size() / children);
  std::map<int, int> count;
  for (size_t f = 0; f < out.size(); ++f) {
    count.clear();
    for (int c = 0; c < children; ++c) ++count[fine[f * children + c]];
    int best = -1, best_count = 0;
    for (const auto& [l, n] : count) {
      if (n > best_count) best = l, best_count = n;
    }
    out[f] = best;
  }
  return out;
}

// Sub-face labels of a midpoint subdivision back on the input mesh, one region per label.
std::vector<int> labels_on_input(const LoadedModel& m, const std::vector<int>& fine, int children, int* segments) {
  const std::vector<int> faces = majority_of_children(fine, children);
  std::vector<int> nodes(m.graph.num_nodes());
  for (int u = 0; u < m.graph.num_nodes(); ++u) nodes[u] = faces[m.graph.node_face[u]];
  compact_labels(nodes);
  const int k = make_labels_connected(m.graph, nodes);
  if (segments) *segments = k;
  return labels_per_face(m.graph, nodes);
}
}  // namespace

ModelResult evaluate_method(const LoadedModel& m, const Registry& registry, const OptionValues& method,
                            const std::string& label, const SegmentPipelineOptions& options,
                            const std::string& seg_path, const std::atomic<bool>* stop, int min_faces) {
  ModelResult r = base_result(m, label);
  r.target_segments = options.num_segments;
  const auto t0 = Clock::now();
  SegmentPipelineResult seg;
  int levels = 0;
  if (min_faces > 0 && m.mesh.num_faces() < min_faces) {
    // Midpoint subdivision keeps face order: input face f is sub-faces [f * 4^levels, (f + 1) * 4^levels).
    TriangleMesh fine = m.mesh;
    while (fine.num_faces() < min_faces) {
      fine = subdivide_midpoint(fine);
      ++levels;
    }
    const DualGraph fine_graph = build_dual_graph(fine, options.graph);
    seg = segment_mesh(fine, fine_graph, registry, method, options, stop);
    const int children = 1 << (2 * levels);
    seg.face_labels = labels_on_input(m, seg.face_labels, children, &seg.num_segments);
    for (auto& prefix : seg.prefix_face_labels) prefix = labels_on_input(m, prefix, children, nullptr);
  } else {
    seg = segment_mesh(m.mesh, m.graph, registry, method, options, stop);
  }
  r.seconds = seconds_since(t0);
  if (seg.interrupted) throw InterruptedError("model " + r.id + " was interrupted");
  r.segments = seg.num_segments;
  r.details = segment_pipeline_json(options, seg);
  if (levels > 0) {
    r.details["subdivided"] = {{"levels", levels}, {"faces", m.mesh.num_faces() << (2 * levels)}};
  }
  if (!seg_path.empty()) write_seg(seg_path, seg.face_labels);
  const MetricMesh metric_mesh(m.mesh);
  r.metrics = average_against(metric_mesh, seg.face_labels, m.humans);
  if (!seg.prefix_face_labels.empty()) {
    // Every K the automatic run passed through, scored like the chosen one.
    Json prefixes = Json::array();
    for (size_t j = 0; j < seg.prefix_face_labels.size(); ++j) {
      const std::vector<int>& labels = seg.prefix_face_labels[j];
      prefixes.push_back({{"splits", j},
                          {"segments", count_labels(labels)},
                          {"metrics", metrics_to_json(average_against(metric_mesh, labels, m.humans))}});
    }
    r.details["prefix_metrics"] = prefixes;
  }
  return r;
}

ModelResult method_failure(const LoadedModel& m, const std::string& label, int target_segments,
                           const std::string& error, double seconds) {
  ModelResult r = base_result(m, label);
  r.target_segments = target_segments;
  r.failed = true;
  r.error = error;
  r.seconds = seconds;
  return r;
}

ModelResult evaluate_segmentation(const LoadedModel& m, const std::vector<int>& face_labels, const std::string& label) {
  if (static_cast<int>(face_labels.size()) != m.mesh.num_faces()) {
    throw InvalidArgumentError("model " + m.model.name + ": " + std::to_string(face_labels.size()) +
                               " labels for " + std::to_string(m.mesh.num_faces()) + " faces");
  }
  ModelResult r = base_result(m, label);
  r.segments = count_labels(face_labels);
  r.metrics = average_against(MetricMesh(m.mesh), face_labels, m.humans);
  return r;
}

int target_segments(const PsbDataset& ds, int id, const std::string& counts) {
  return target_segments(psb_to_dataset(ds), std::to_string(id), counts);
}

std::vector<SummaryRow> summarize(const std::vector<ModelResult>& results) {
  std::map<std::pair<std::string, std::string>, std::vector<const ModelResult*>> groups;
  std::vector<std::string> method_order;
  for (const auto& r : results) {
    if (std::find(method_order.begin(), method_order.end(), r.method) == method_order.end()) {
      method_order.push_back(r.method);
    }
    groups[{r.method, r.category}].push_back(&r);
    groups[{r.method, "all"}].push_back(&r);
  }
  std::vector<SummaryRow> rows;
  for (const auto& method : method_order) {
    std::vector<std::string> categories = {"all"};
    std::set<std::string> seen;
    for (const auto& r : results) {
      if (r.method == method && seen.insert(r.category).second) categories.push_back(r.category);
    }
    for (const auto& category : categories) {
      const auto& members = groups[{method, category}];
      SummaryRow row;
      row.method = method;
      row.category = category;
      MetricsMean metrics;
      for (const ModelResult* r : members) {
        if (r->failed) {
          ++row.failed;
          continue;
        }
        ++row.models;
        metrics.add(r->metrics);
        row.mean_segments += r->segments;
        row.mean_target_segments += r->target_segments;
        row.mean_human_segments += r->human_mean_segments;
      }
      row.mean = metrics.mean();
      row.cd_models = metrics.cut_discrepancy_count();
      const double inv = row.models > 0 ? 1.0 / row.models : 0.0;
      for (double* x : {&row.mean_segments, &row.mean_target_segments, &row.mean_human_segments}) {
        *x *= inv;
      }
      rows.push_back(row);
    }
  }
  return rows;
}

namespace {
std::string cell(double x) { return std::isnan(x) ? "" : format_double(x); }

std::string metric_cells(const SegmentationMetrics& m) {
  return cell(m.cut_discrepancy) + "," + cell(m.hamming) + "," + cell(m.hamming_rm) + "," + cell(m.hamming_rf) + "," +
         cell(m.rand_index) + "," + cell(m.gce) + "," + cell(m.lce) + "," + cell(m.gce_area) + "," + cell(m.lce_area);
}
const char* kMetricHeader = "cut_discrepancy,hamming,hamming_rm,hamming_rf,rand_index,gce,lce,gce_area,lce_area";
}  // namespace

std::string per_model_csv(const std::vector<ModelResult>& results) {
  std::string out = std::string("method,id,category,faces,target_segments,segments,human_segmentations,"
                                "human_mean_segments,") + kMetricHeader + "\n";
  for (const auto& r : results) {
    if (r.failed) continue;
    out += r.method + "," + r.id + "," + r.category + "," + std::to_string(r.faces) + "," +
           std::to_string(r.target_segments) + "," + std::to_string(r.segments) + "," +
           std::to_string(r.human_segmentations) + "," + format_double(r.human_mean_segments) + "," +
           metric_cells(r.metrics) + "\n";
  }
  return out;
}

std::string timings_csv(const std::vector<ModelResult>& results) {
  std::string out = "method,id,category,seconds\n";
  for (const auto& r : results) {
    if (r.failed || r.method == "Human" || r.method == "None" || r.method == "Every") continue;
    out += r.method + "," + r.id + "," + r.category + "," + format_double(r.seconds) + "\n";
  }
  return out;
}

namespace {
// A CSV field, quoted when it holds a separator, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
}  // namespace

std::string failures_csv(const std::vector<ModelResult>& results) {
  std::string out = "method,id,category,error\n";
  for (const auto& r : results) {
    if (r.failed) out += r.method + "," + r.id + "," + r.category + "," + csv_field(r.error) + "\n";
  }
  return out;
}

std::string summary_csv(const std::vector<SummaryRow>& rows) {
  const bool failures = std::any_of(rows.begin(), rows.end(), [](const SummaryRow& r) { return r.failed > 0; });
  std::string out = std::string("method,category,models,cd_models,") + kMetricHeader +
                    ",mean_segments,mean_target_segments,mean_human_segments" + (failures ? ",failed" : "") + "\n";
  for (const auto& r : rows) {
    out += r.method + "," + r.category + "," + std::to_string(r.models) + "," + std::to_string(r.cd_models) + "," +
           metric_cells(r.mean) + "," + format_double(r.mean_segments) + "," +
           format_double(r.mean_target_segments) + "," + format_double(r.mean_human_segments) +
           (failures ? "," + std::to_string(r.failed) : "") + "\n";
  }
  return out;
}

}  // namespace randcuts
