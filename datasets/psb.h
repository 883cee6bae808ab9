// Loader for a Princeton Segmentation Benchmark folder (Chen et al. 2009),
// laid out as MeshsegBenchmark-1.0/:
//   data/off/N.off, data/seg/Benchmark/N/N_j.seg,
//   util/parameters/nSeg-By{Model,Category,Dataset}.txt (line N = K for model N).
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace randcuts {

struct PsbModel {
  int id = 0;
  std::string category;
  std::string mesh_path;
  std::vector<std::string> human_segmentations;  // sorted by segmentation index j
};

struct PsbDataset {
  std::string root;
  std::vector<PsbModel> models;  // ascending id
  // Target segment counts per model id from util/parameters/nSeg-*.txt
  // ("by-model", "by-category", "by-dataset"); absent files are omitted.
  std::map<std::string, std::map<int, int>> segment_counts;
  // data/off files that are not benchmark models, each with why (ids outside
  // 1-400, the excluded Spring ids 261-280, names that are not ids).
  std::vector<std::string> skipped;

  const PsbModel* find(int id) const;
};

// The benchmark's 19 categories by id range (1-20 Human, 21-40 Cup, ...);
// ids 261-280 (Spring) are excluded by the benchmark and return "".
std::string psb_category(int id);

// Scans `root` (the MeshsegBenchmark-1.0 folder, or a folder containing it).
// Throws IoError / FormatError naming what is missing.
PsbDataset load_psb(const std::string& root);

// Reads a .seg file: one integer label per line, exactly `num_faces` lines
// (num_faces < 0: any count). Throws FormatError naming file and line.
std::vector<int> read_seg(const std::string& path, int num_faces = -1);
// The same on file content; `path` names it in messages.
std::vector<int> parse_seg(std::string_view text, const std::string& path, int num_faces = -1);
void write_seg(const std::string& path, const std::vector<int>& labels);
// One non-negative integer per non-blank line (surrounding blanks and a CR
// ignored), as .seg and MeshCNN's .eseg files hold them; a bad line throws
// FormatError "path:line: expected a non-negative WHAT, found '…'".
std::vector<int> parse_label_lines(std::string_view text, const std::string& path, const std::string& what,
                                   size_t expected_count = 0);

// The folder $<variable> names, else $RANDCUTS_DATA_DIR/<sub>; "" if neither exists.
std::string data_dir_from_environment(const char* variable, const char* sub);
// Where tests and tools find the data: $RANDCUTS_PSB_DIR, else
// $RANDCUTS_DATA_DIR/MeshsegBenchmark-1.0; "" if neither exists.
std::string psb_dir_from_environment();
// $RANDCUTS_POSES_DIR, else $RANDCUTS_DATA_DIR/poses; "" if neither exists.
std::string poses_dir_from_environment();

}  // namespace randcuts
