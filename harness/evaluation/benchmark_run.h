// `eval` as a library call: one method (and the benchmark's reference rows)
// over the models of a PSB folder, resumable through per-model result files
// under <out>/results/<row>/<id>.json keyed by a hash of the configuration.
#pragma once

#include "algorithms/pipeline.h"
#include "algorithms/registry.h"
#include "harness/evaluation/evaluation.h"

#include <atomic>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace randcuts {

struct BenchmarkRunOptions {
  std::string psb;                 // benchmark folder (MeshsegBenchmark-1.0 or its parent)
  std::string out;                 // output folder; finished rows are reused
  OptionValues method;             // resolved method options
  std::string label;               // row name ("" = the method name)
  PartitionOptions sampling;       // per partition function (threads: 1; parallelism is across models)
  SegmentPipelineOptions segmentation;
  std::string counts = "by-model"; // see target_segments()
  std::vector<int> models;         // model ids; empty = all
  int limit = 0;                   // only the first N selected models (0 = all)
  std::set<ReferenceRow> references = {ReferenceRow::Human, ReferenceRow::None, ReferenceRow::Every};
  bool references_only = false;
  int jobs = 0;                    // models in parallel (0 = all cores); results do not depend on it
  bool quiet = false;              // no progress line per model on stderr
  std::vector<std::string> command_line;  // for provenance
};

struct BenchmarkRunResult {
  bool interrupted = false;
  int models = 0;
  std::vector<std::pair<std::string, std::string>> outputs;  // (what, path)
};

BenchmarkRunResult run_benchmark(const Registry& registry, const BenchmarkRunOptions& options,
                                 const std::atomic<bool>* stop);

// "1,2,21-30" -> {1, 2, 21, ..., 30}; InvalidArgumentError on a bad item.
std::vector<int> parse_model_list(const std::string& text);
// "human,none,every" or "off" -> rows.
std::set<ReferenceRow> parse_reference_rows(const std::string& text);

}  // namespace randcuts
