#include "datasets/psb.h"

#include "algorithms/framework/errors.h"
#include "algorithms/io/mesh_io.h"
#include "algorithms/framework/provenance.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace randcuts {

std::string psb_category(int id) {
  static const char* names[] = {"Human", "Cup",     "Glasses",   "Airplane", "Ant",     "Chair",   "Octopus",
                                "Table", "Teddy",   "Hand",      "Plier",    "Fish",    "Bird",    "",
                                "Armadillo", "Bust", "Mech",     "Bearing",  "Vase",    "Fourleg"};
  if (id < 1 || id > 400) return "";
  return names[(id - 1) / 20];
}

const PsbModel* PsbDataset::find(int id) const {
  for (const auto& m : models) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

namespace {
bool parse_int(const std::string& s, int& out) {
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

std::map<int, int> read_counts(const fs::path& path) {
  std::map<int, int> out;
  std::ifstream in(path);
  std::string line;
  int id = 0;
  while (std::getline(in, line)) {
    ++id;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty()) continue;
    int k = 0;
    if (!parse_int(line, k)) throw FormatError(path.string() + ":" + std::to_string(id) + ": expected a segment count");
    out[id] = k;
  }
  return out;
}
}  // namespace

PsbDataset load_psb(const std::string& root_arg) {
  fs::path root(root_arg);
  if (!fs::exists(root / "data" / "off") && fs::exists(root / "MeshsegBenchmark-1.0")) root /= "MeshsegBenchmark-1.0";
  const fs::path off_dir = root / "data" / "off";
  if (!fs::is_directory(off_dir)) {
    throw IoError(root_arg + ": not a benchmark folder (no data/off directory)");
  }
  PsbDataset ds;
  ds.root = root.string();
  for (const auto& entry : fs::directory_iterator(off_dir)) {
    if (entry.path().extension() != ".off") continue;
    int id = 0;
    const std::string file = entry.path().filename().string();
    if (!parse_int(entry.path().stem().string(), id)) {
      ds.skipped.push_back(file + ": not a model id (the benchmark names its meshes N.off)");
      continue;
    }
    PsbModel m;
    m.id = id;
    m.category = psb_category(id);
    if (m.category.empty()) {
      ds.skipped.push_back(file + (id >= 261 && id <= 280 ? ": Spring (261-280) is excluded by the benchmark"
                                                          : ": the benchmark's ids are 1-400 (score other meshes "
                                                            "through a manifest)"));
      continue;
    }
    m.mesh_path = entry.path().string();
    const fs::path seg_dir = root / "data" / "seg" / "Benchmark" / std::to_string(id);
    std::vector<std::pair<int, std::string>> segs;
    if (fs::is_directory(seg_dir)) {
      for (const auto& s : fs::directory_iterator(seg_dir)) {
        const std::string stem = s.path().stem().string();
        const auto us = stem.find('_');
        int j = 0;
        if (s.path().extension() == ".seg" && us != std::string::npos && parse_int(stem.substr(us + 1), j)) {
          segs.emplace_back(j, s.path().string());
        }
      }
    }
    std::sort(segs.begin(), segs.end());
    for (auto& [j, p] : segs) m.human_segmentations.push_back(p);
    ds.models.push_back(std::move(m));
  }
  std::sort(ds.models.begin(), ds.models.end(), [](const PsbModel& a, const PsbModel& b) { return a.id < b.id; });
  std::sort(ds.skipped.begin(), ds.skipped.end());
  if (ds.models.empty()) throw IoError(off_dir.string() + ": no benchmark meshes (N.off) found");
  const fs::path params = root / "util" / "parameters";
  const std::pair<const char*, const char*> files[] = {
      {"by-model", "nSeg-ByModel.txt"}, {"by-category", "nSeg-ByCategory.txt"}, {"by-dataset", "nSeg-ByDataset.txt"}};
  for (const auto& [key, file] : files) {
    if (fs::exists(params / file)) ds.segment_counts[key] = read_counts(params / file);
  }
  return ds;
}

std::vector<int> read_seg(const std::string& path, int num_faces) { return parse_seg(read_file(path), path, num_faces); }

std::vector<int> parse_label_lines(std::string_view text, const std::string& path, const std::string& what,
                                   size_t expected) {
  std::vector<int> labels;
  labels.reserve(expected);
  size_t i = 0;
  long long line = 1;
  while (i < text.size()) {
    size_t j = text.find('\n', i);
    if (j == std::string::npos) j = text.size();
    std::string_view s(text.data() + i, j - i);
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    if (!s.empty()) {
      int v = 0;
      const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
      if (ec != std::errc() || p != s.data() + s.size() || v < 0) {
        throw FormatError(path + ":" + std::to_string(line) + ": expected a non-negative " + what + ", found '" +
                          excerpt(s) + "'");
      }
      labels.push_back(v);
    }
    i = j + 1;
    ++line;
  }
  return labels;
}

std::vector<int> parse_seg(std::string_view text, const std::string& path, int num_faces) {
  std::vector<int> labels = parse_label_lines(text, path, "segment label", std::max(num_faces, 0));
  if (num_faces >= 0 && labels.size() != static_cast<size_t>(num_faces)) {
    throw FormatError(path + ": has " + with_commas(static_cast<long long>(labels.size())) +
                      " labels but the mesh has " + with_commas(num_faces) + " faces");
  }
  return labels;
}

void write_seg(const std::string& path, const std::vector<int>& labels) {
  std::string out;
  out.reserve(labels.size() * 3);
  for (int l : labels) {
    out += std::to_string(l);
    out += '\n';
  }
  write_file_atomic(path, out);
}

std::string data_dir_from_environment(const char* var, const char* sub) {
  if (const char* d = std::getenv(var); d && *d && fs::is_directory(d)) return d;
  if (const char* d = std::getenv("RANDCUTS_DATA_DIR"); d && *d) {
    const fs::path p = fs::path(d) / sub;
    if (fs::is_directory(p)) return p.string();
  }
  return "";
}

std::string psb_dir_from_environment() { return data_dir_from_environment("RANDCUTS_PSB_DIR", "MeshsegBenchmark-1.0"); }
std::string poses_dir_from_environment() { return data_dir_from_environment("RANDCUTS_POSES_DIR", "poses"); }

}  // namespace randcuts
