// A labelled collection of meshes, whatever its folder layout: the models,
// their ground-truth label files and optional target segment counts. One
// loader per format, chosen by what the path holds or by name:
//   psb       the Princeton Segmentation Benchmark folder (datasets/psb.h);
//   meshcnn   one of MeshCNN's segmentation sets: train/ and test/ .obj
//             meshes, per-edge labels in seg/NAME.eseg (datasets/meshcnn.h);
//   manifest  a CSV or JSON file listing id, mesh, label files and optional
//             K and category per model (datasets/manifest.h).
#pragma once

#include "datasets/ground_truth.h"
#include "datasets/psb.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace randcuts {

struct DatasetModel {
  // Names its result files (results/<row>/<name>.json, seg/<row>/<name>.seg):
  // the PSB id, the MeshCNN file stem, the manifest id.
  std::string name;
  // Sample seeds derive from (run seed, seed_key): the value of an all-digit
  // name (so the PSB's ids keep their seeds), else a 64-bit FNV-1a hash of
  // the name; a model's results do not depend on the rest of the collection.
  uint64_t seed_key = 0;
  std::string category;      // per-category summaries (manifest without one: the data set's name)
  std::string split;         // MeshCNN: "train" or "test"; else ""
  std::string mesh_path;
  std::vector<std::string> ground_truths;  // label files, in order
  int segments = 0;          // K the collection gives for the model (PSB nSeg-ByModel, manifest); 0 = none
};

struct Dataset {
  std::string root;          // the folder (or manifest file) it was read from
  std::string format;        // "psb", "meshcnn" or "manifest"
  std::string name;          // e.g. "MeshsegBenchmark-1.0", "coseg_aliens"
  std::vector<DatasetModel> models;  // in evaluation order
  // PSB only: K per model name from util/parameters/nSeg-*.txt ("by-model",
  // "by-category", "by-dataset").
  std::map<std::string, std::map<std::string, int>> segment_counts;
  // Files the loader skipped, each with why (printed once by eval).
  std::vector<std::string> skipped;

  const DatasetModel* find(const std::string& name) const;
};

// "auto" decides by what `path` holds: a file is a manifest; a folder with
// data/off (or a MeshsegBenchmark-1.0 inside) is the PSB; a folder with seg/
// and train/ or test/ is a MeshCNN set. FormatError / IoError otherwise,
// naming the path and what was looked for.
Dataset load_dataset(const std::string& path, const std::string& format = "auto");

// The PSB folder as a Dataset (names = ids, categories of the benchmark).
Dataset psb_as_dataset(const std::string& root);
// One benchmark model as a data-set model: name = id, seed key = id, its human segmentations.
DatasetModel psb_dataset_model(const PsbModel& model);
Dataset psb_to_dataset(const PsbDataset& psb);

// FNV-1a 64 of the name, or its value when all digits (see seed_key).
uint64_t model_seed_key(const std::string& name);

// Orders names as numbers where both are all digits, else as text.
bool model_name_less(const std::string& a, const std::string& b);

// A --models selection: comma-separated names, or numeric ranges "a-b" that
// match the models whose all-digit names have a value in [a, b]. Returns
// names in the data set's order; InvalidArgumentError names one that is not
// in the data set. An empty text selects every model.
std::vector<std::string> select_models(const Dataset& dataset, const std::string& text);

// The target K of a model for a --counts choice:
//   "by-model"     the collection's K for it (PSB nSeg-ByModel, the
//                  manifest's column), else the ground truth's segment count
//                  under the protocol (the rounded mean over its files);
//   "by-category", "by-dataset"  PSB: its nSeg files; other collections: the
//                  rounded mean of by-model over the category / data set;
//   "auto"         0 (automatic);
//   a number, or a CSV file of id,segments rows (contains '/' or ends .csv).
// `ground_truth_segments` maps names to their ground truths' segment count
// (only needed for collections without their own K).
int target_segments(const Dataset& dataset, const std::string& name, const std::string& counts,
                    const std::map<std::string, double>& ground_truth_segments = {});
bool is_counts_file(const std::string& counts);
// name -> K from such a file (header "id,..." allowed); FormatError on a bad row.
std::map<std::string, int> read_segment_counts(const std::string& path);

// Where tests and tools find MeshCNN's sets: $RANDCUTS_MESHCNN_DIR, else
// $RANDCUTS_DATA_DIR/meshcnn-seg; "" if neither exists.
std::string meshcnn_dir_from_environment();

}  // namespace randcuts
