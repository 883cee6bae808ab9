#include "datasets/dataset.h"

#include "algorithms/framework/errors.h"
#include "algorithms/framework/options.h"
#include "algorithms/io/files.h"
#include "datasets/manifest.h"
#include "datasets/meshcnn.h"
#include "datasets/psb.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>

namespace fs = std::filesystem;

namespace randcuts {

namespace {
bool all_digits(const std::string& s) {
  return !s.empty() && s.size() <= 18 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}
uint64_t digits_value(const std::string& s) { return std::stoull(s); }

bool parse_positive(const std::string& s, int& out) {
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size() && out >= 1;
}
}  // namespace

const DatasetModel* Dataset::find(const std::string& name) const {
  for (const auto& m : models) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

uint64_t model_seed_key(const std::string& name) {
  if (all_digits(name)) return digits_value(name);
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : name) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

bool model_name_less(const std::string& a, const std::string& b) {
  if (all_digits(a) && all_digits(b)) {
    const uint64_t x = digits_value(a), y = digits_value(b);
    if (x != y) return x < y;
  }
  return a < b;
}

DatasetModel psb_dataset_model(const PsbModel& p) {
  DatasetModel m;
  m.name = std::to_string(p.id);
  m.seed_key = static_cast<uint64_t>(p.id);
  m.category = p.category;
  m.mesh_path = p.mesh_path;
  m.ground_truths = p.human_segmentations;
  return m;
}

Dataset psb_to_dataset(const PsbDataset& psb) {
  Dataset ds;
  ds.root = psb.root;
  ds.format = "psb";
  ds.name = fs::path(psb.root).lexically_normal().filename().string();
  ds.skipped = psb.skipped;
  for (const auto& [key, counts] : psb.segment_counts) {
    for (const auto& [id, k] : counts) ds.segment_counts[key][std::to_string(id)] = k;
  }
  const auto by_model = psb.segment_counts.find("by-model");
  for (const PsbModel& p : psb.models) {
    DatasetModel m = psb_dataset_model(p);
    if (by_model != psb.segment_counts.end()) {
      const auto k = by_model->second.find(p.id);
      if (k != by_model->second.end()) m.segments = k->second;
    }
    ds.models.push_back(std::move(m));
  }
  return ds;
}

Dataset psb_as_dataset(const std::string& root) { return psb_to_dataset(load_psb(root)); }

Dataset load_dataset(const std::string& path, const std::string& format) {
  std::error_code ec;
  if (format == "psb") return psb_as_dataset(path);
  if (format == "meshcnn") return load_meshcnn_set(path);
  if (format == "manifest") return load_manifest(path);
  if (format != "auto") throw InvalidArgumentError("--format must be auto, psb, meshcnn or manifest, got '" + format + "'");
  const fs::path p(path);
  if (fs::is_regular_file(p, ec)) return load_manifest(path);
  if (!fs::is_directory(p, ec)) throw IoError(path + ": no such file or folder");
  if (fs::is_directory(p / "data" / "off", ec) || fs::is_directory(p / "MeshsegBenchmark-1.0", ec)) return psb_as_dataset(path);
  if (fs::is_directory(p / "seg", ec) && (fs::is_directory(p / "train", ec) || fs::is_directory(p / "test", ec))) {
    return load_meshcnn_set(path);
  }
  // A folder of MeshCNN sets (meshcnn-seg/): name them rather than guess.
  std::vector<std::string> sets;
  for (const auto& e : fs::directory_iterator(p, ec)) {
    if (e.is_directory(ec) && fs::is_directory(e.path() / "seg", ec)) sets.push_back(e.path().filename().string());
  }
  std::sort(sets.begin(), sets.end());
  if (!sets.empty()) {
    std::string list;
    for (const auto& s : sets) list += (list.empty() ? "" : ", ") + s;
    throw IoError(path + ": holds several MeshCNN sets (" + list + "); evaluate one set folder at a time");
  }
  throw IoError(path + ": not a data set (no data/off of the Princeton benchmark, no seg/ with train/ or test/ of a "
                "MeshCNN set; a manifest is a .csv or .json file)");
}

std::vector<std::string> select_models(const Dataset& ds, const std::string& text) {
  std::vector<std::string> out;
  std::set<std::string> taken;
  auto take = [&](const std::string& name) {
    if (taken.insert(name).second) out.push_back(name);
  };
  if (text.empty()) {
    for (const auto& m : ds.models) take(m.name);
    return out;
  }
  for (const std::string& item : split_list(text)) {
    if (ds.find(item)) {
      take(item);
      continue;
    }
    // A number or a range a-b of numbers: the models whose all-digit names lie in it.
    const auto dash = item.find('-', 1);
    const std::string lo = dash == std::string::npos ? item : item.substr(0, dash);
    const std::string hi = dash == std::string::npos ? item : item.substr(dash + 1);
    if (!all_digits(lo) || !all_digits(hi)) {
      throw InvalidArgumentError("--models: model '" + excerpt(item) + "' is not in " + excerpt(ds.root));
    }
    const uint64_t a = digits_value(lo), b = digits_value(hi);
    std::vector<const DatasetModel*> in_range;
    for (const auto& m : ds.models) {
      if (all_digits(m.name) && digits_value(m.name) >= a && digits_value(m.name) <= b) in_range.push_back(&m);
    }
    if (in_range.empty()) {
      throw InvalidArgumentError("--models: " + std::string(dash == std::string::npos ? "model " : "no model in ") + excerpt(item) +
                                 (dash == std::string::npos ? " is not in " : " in ") + excerpt(ds.root));
    }
    std::stable_sort(in_range.begin(), in_range.end(), [](const DatasetModel* x, const DatasetModel* y) {
      return model_name_less(x->name, y->name);
    });
    for (const DatasetModel* m : in_range) take(m->name);
  }
  return out;
}

std::map<std::string, int> read_segment_counts(const std::string& path) {
  std::map<std::string, int> counts;
  const std::string text = read_file(path);
  size_t line_start = 0;
  int line = 0;
  while (line_start < text.size()) {
    size_t end = text.find('\n', line_start);
    if (end == std::string::npos) end = text.size();
    std::string row = text.substr(line_start, end - line_start);
    line_start = end + 1;
    ++line;
    if (!row.empty() && row.back() == '\r') row.pop_back();
    if (row.empty() || (line == 1 && row.rfind("id", 0) == 0)) continue;  // header
    const auto comma = row.find(',');
    int k = 0;
    if (comma == std::string::npos || comma == 0 || !parse_positive(row.substr(comma + 1), k)) {
      throw FormatError(path + ":" + std::to_string(line) + ": expected 'id,segments' with segments >= 1");
    }
    counts[row.substr(0, comma)] = k;
  }
  return counts;
}

bool is_counts_file(const std::string& counts) {
  return counts.find('/') != std::string::npos || (counts.size() > 4 && counts.substr(counts.size() - 4) == ".csv");
}

int target_segments(const Dataset& ds, const std::string& name, const std::string& counts,
                    const std::map<std::string, double>& ground_truth_segments) {
  if (counts == "auto") return 0;
  if (is_counts_file(counts)) {
    const std::map<std::string, int> file = read_segment_counts(counts);
    auto k = file.find(name);
    if (k == file.end() && all_digits(name)) k = file.find(std::to_string(digits_value(name)));
    if (k == file.end()) throw FormatError(counts + ": no count for model " + name);
    return k->second;
  }
  int number = 0;
  if (parse_positive(counts, number)) return number;
  if (counts != "by-model" && counts != "by-category" && counts != "by-dataset") {
    throw InvalidArgumentError("--counts must be by-model, by-category, by-dataset, auto, a positive number or a "
                               "CSV file of id,segments, got '" + counts + "'");
  }
  if (ds.format == "psb") {
    const auto it = ds.segment_counts.find(counts);
    if (it == ds.segment_counts.end()) throw IoError(ds.root + ": util/parameters has no nSeg file for " + counts);
    const auto k = it->second.find(name);
    if (k == it->second.end() || k->second < 1) {
      throw FormatError(ds.root + ": nSeg file for " + counts + " has no count for model " + name);
    }
    return k->second;
  }
  auto own = [&](const DatasetModel& m) -> double {
    if (m.segments > 0) return m.segments;
    const auto g = ground_truth_segments.find(m.name);
    if (g == ground_truth_segments.end()) {
      throw InvalidArgumentError("--counts " + counts + ": the ground truth of model " + m.name + " was not read");
    }
    return g->second;
  };
  const DatasetModel* model = ds.find(name);
  if (!model) throw InvalidArgumentError("model " + name + " is not in " + ds.root);
  double sum = 0;
  int n = 0;
  for (const auto& m : ds.models) {
    const bool member = counts == "by-model" ? &m == model : counts == "by-dataset" || m.category == model->category;
    if (!member) continue;
    sum += own(m);
    ++n;
  }
  return std::max(1, static_cast<int>(std::lround(sum / n)));
}

std::string meshcnn_dir_from_environment() { return data_dir_from_environment("RANDCUTS_MESHCNN_DIR", "meshcnn-seg"); }

}  // namespace randcuts
