// Building blocks the experiments share: prepared (decimated) meshes,
// partition functions and segmentations of a method with given settings.
#pragma once

#include "algorithms/graph/dual_graph.h"
#include "algorithms/sampling/partition_function.h"
#include "harness/experiments/experiment_types.h"
#include "harness/experiments/vertex_noise.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace randcuts {

struct PreparedMesh {
  std::string name;   // short name for the CSV (file stem, plus @faces when decimated)
  std::string path;
  std::string sha256; // of the input file
  TriangleMesh mesh;
  DualGraph graph;
  bool persistent = false;  // lives for the whole process: results on it may be memoized
};

// The mesh at `path`, quadric-decimated to `max_faces` if it has more (0 = as is).
// Cached for the process: experiments reuse meshes across units.
const PreparedMesh& prepared_mesh(const std::string& path, int max_faces = 0);
// The mesh at `path` with exactly `faces` faces: midpoint-subdivided until it
// has enough, then quadric-decimated (the timing and tessellation ladders).
const PreparedMesh& mesh_with_faces(const std::string& path, int faces);
// A mesh built in memory (noise, synthetic); not cached.
std::shared_ptr<PreparedMesh> prepared_from(const std::string& name, TriangleMesh mesh);

// The settings an experiment runs: --settings FILE (narrowed by --methods
// labels) if given, else `defaults` or --methods, each with the --set options.
std::vector<MethodSetting> method_settings(const ExperimentOptions& o, const std::vector<std::string>& defaults);
// Picks settings by label (--methods with a settings list); unknown labels are errors.
std::vector<MethodSetting> select_settings(const std::vector<MethodSetting>& all, const std::vector<std::string>& labels,
                                           const std::string& experiment);
// Appended to unit keys (not to seeds): "" for a method under its own name
// with its defaults (the keys of earlier revisions), else "|{method,k=v,...}",
// so a changed option never reuses a finished unit.
std::string setting_key_suffix(const MethodSetting& s);

// Results on persistent meshes are memoized by (mesh, method, options, samples, seed).
PartitionResult partition_of(const Registry& registry, const PreparedMesh& m, const MethodSetting& method, int samples, uint64_t seed,
                             int threads, bool track_convergence = false);

// K-way segmentation (paper §7.2 for segmenters, the method's own otherwise)
// on the prepared mesh itself (no further decimation); per face labels.
std::vector<int> segmentation_of(const Registry& registry, const PreparedMesh& m, const MethodSetting& method, int k, int samples,
                                 uint64_t seed, int threads);

// Seed of a unit: derived from the run seed and the unit's identity, so it
// does not depend on which other units exist, nor on where the data lives:
// mesh paths in the identity count only by their folder and file name
// (portable_identity), so a data set unpacked elsewhere draws the same samples.
uint64_t unit_seed(uint64_t seed, const std::string& identity);
std::string portable_identity(const std::string& identity);

Json file_record(const std::string& path);

// K for segmenting a mesh: the benchmark's count by model for a PSB mesh,
// else `fallback`.
int segments_for(const ExperimentOptions& o, const std::string& path, int fallback = 6);

// Pose files (*.obj) of one animal of the pose sets, sorted by name.
std::vector<std::string> pose_files(const std::string& poses_dir, const std::string& animal);
// For each cut of one list the best Jaccard overlap (arc sets) with a cut of
// the other, averaged over both lists.
double cut_list_agreement(const std::vector<ConsistentCut>& a, const std::vector<ConsistentCut>& b);
// One PSB model segmented with K by model and scored against its humans:
// rows ri_vs_humans and cd_vs_humans for the method, and ri_vs_humans of the
// Human row (last); setting = the model's category.
std::vector<ExperimentRow> psb_agreement_rows(const ExperimentOptions& o, int id, const MethodSetting& m, int samples,
                                              uint64_t seed);

// Per-face labels of `from` carried to the faces of `to` (closest face).
std::vector<int> transfer_labels(const PreparedMesh& from, const std::vector<int>& labels, const PreparedMesh& to);

// Length-weighted Pearson correlation of two per-edge functions.
double weighted_correlation(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& w);

// Where tests and users find default meshes.
std::string embedded_mesh(const std::string& name);  // datasets/meshes/<name>
std::string psb_mesh(const ExperimentOptions& o, int id);  // "" if no PSB folder

std::string csv_escape(const std::string& s);

}  // namespace randcuts
