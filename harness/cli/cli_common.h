// Pieces shared by the subcommands: mesh loading with timings, the method
// and sampling options every sampling command takes, and their JSON records.
#pragma once

#include "algorithms/dual_graph.h"
#include "algorithms/partition_function.h"
#include "algorithms/registry.h"
#include "algorithms/provenance.h"
#include "algorithms/pipeline.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

namespace randcuts {

struct LoadedMesh {
  std::string path;
  std::string sha256;
  TriangleMesh mesh;
  DualGraph graph;
  MeshSummary summary;
  double read_seconds = 0;
  double graph_seconds = 0;
};
LoadedMesh load_mesh(const std::string& path, const DualGraphOptions& options);
Json mesh_json(const LoadedMesh& loaded);

struct GraphArgs {
  double alpha = DualGraphOptions{}.alpha;
  DualGraphOptions options() const;
};
void add_graph_options(CLI::App& cmd, GraphArgs& args);

struct MethodArgs {
  std::string method = "mincut";
  std::vector<std::string> sets;
  OptionValues resolve(const Registry& registry) const;
};
void add_method_options(CLI::App& cmd, MethodArgs& args, const std::string& default_method = "mincut");

struct SamplingArgs {
  int iterations = 400;
  unsigned long long seed = 1;
  int threads = 0;
  std::string weighting = "uniform";
  PartitionOptions options() const;
};
void add_sampling_options(CLI::App& cmd, SamplingArgs& args);
Json sampling_json(const PartitionOptions& options, const PartitionResult& result);

struct SegmentationArgs {
  std::string k = "auto";
  int max_segments = SegmentPipelineOptions{}.max_segments;
  int max_faces = SegmentPipelineOptions{}.max_faces;
  double auto_growth = AutoStopRule{}.cost_growth;
  double refine_band = SegmentPipelineOptions{}.refine_band;
  SegmentPipelineOptions options(const PartitionOptions& sampling, const DualGraphOptions& graph) const;
};
void add_segmentation_options(CLI::App& cmd, SegmentationArgs& args);
// "auto" -> 0, else a positive integer.
int parse_segment_count(const std::string& text);

// Prints "<what>: <path>" lines for the files a command wrote.
void print_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);

// Exit code for a finished command: 130 if it was interrupted, else 0.
int finish_status(bool interrupted);

}  // namespace randcuts
