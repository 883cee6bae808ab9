// The segmentation pipeline shared by `segment`, `run` and `eval`: optional
// decimation (paper §6.1 works at <= 4K faces), the method's segmentation on
// the working mesh, and the transfer of labels back to every input face.
#pragma once

#include "algorithms/registry.h"
#include "algorithms/segmentation.h"
#include "harness/provenance.h"

#include <atomic>
#include <string>
#include <vector>

namespace randcuts {

struct SegmentPipelineOptions {
  int num_segments = 0;        // K; 0 = automatic
  int max_segments = 20;       // bound for automatic K
  int max_faces = 4000;        // decimate meshes with more faces first; 0 = never
  PartitionOptions sampling;   // per partition function
  AutoStopRule auto_rule;
  DualGraphOptions graph;      // dual graph of the working mesh
};

struct SegmentPipelineResult {
  std::vector<int> face_labels;  // one per input face, 0..num_segments-1, each label connected
  int num_segments = 0;
  bool decimated = false;
  int working_faces = 0;
  bool interrupted = false;
  HierarchicalSegmentationResult hierarchy;  // for segmenter-driven methods
  double seconds_decimation = 0, seconds_segmentation = 0, seconds_transfer = 0;
};

// `graph` is the dual graph of `mesh` (used for the final connectivity pass).
SegmentPipelineResult segment_mesh(const TriangleMesh& mesh, const DualGraph& graph, const Registry& registry,
                                   const OptionValues& method, const SegmentPipelineOptions& options,
                                   const std::atomic<bool>* stop = nullptr);

Json segment_pipeline_json(const SegmentPipelineOptions& options, const SegmentPipelineResult& result);

}  // namespace randcuts
