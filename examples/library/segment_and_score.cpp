// The whole randcuts pipeline from code, no CLI: read a mesh, build the dual
// graph, compute the partition function, rank the most consistent cuts,
// segment (with decimation above 4,000 faces and labels mapped back to every
// input face), and score the result against reference segmentations.
//
//   segment_and_score MESH K [REFERENCE.seg ...] [--plugin PLUGIN.so --method NAME]
//
// Prints one JSON object (the numbers, every option used, the provenance).
#include <randcuts/randcuts.h>

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  using namespace randcuts;
  std::vector<std::string> args(argv + 1, argv + argc), references;
  std::string method = "mincut", plugin;
  for (size_t i = 2; i < args.size(); ++i) {
    if (args[i] == "--plugin" && i + 1 < args.size()) plugin = args[++i];
    else if (args[i] == "--method" && i + 1 < args.size()) method = args[++i];
    else references.push_back(args[i]);
  }
  if (args.size() < 2) {
    std::cerr << "usage: segment_and_score MESH K [REFERENCE.seg ...] [--plugin P.so --method NAME]\n";
    return 2;
  }
  try {
    Registry registry = builtin_registry();  // ours: no process-wide registry exists
    if (!plugin.empty()) load_plugin(registry, plugin);

    const TriangleMesh mesh = read_mesh(args[0]);
    const DualGraph graph = build_dual_graph(mesh);
    const OptionValues values = registry.resolve_checked(method, {});

    PartitionOptions sampling;  // paper defaults: 400 samples, seed 1
    const PartitionResult pf = partition_function_of(MeshContext{mesh, graph}, registry, values, sampling);
    const std::vector<ConsistentCut> cuts = most_consistent_cuts(graph, pf, 5);

    SegmentPipelineOptions seg;
    seg.num_segments = std::stoi(args[1]);
    seg.sampling = sampling;
    const SegmentPipelineResult segmentation = segment_mesh(mesh, graph, registry, values, seg);

    Json out = provenance_json({argv, argv + argc}, registry);
    out["method"] = method_json(values);
    out["faces"] = mesh.num_faces();
    out["samples"] = pf.samples_completed;
    out["top_cut_consistency"] = cuts.empty() ? 0.0 : cuts.front().consistency;
    out["segmentation"] = segment_pipeline_json(seg, segmentation);
    if (!references.empty()) {
      std::vector<std::vector<int>> refs;
      for (const auto& r : references) refs.push_back(read_seg(r, mesh.num_faces()));
      const SegmentationMetrics m = average_against(MetricMesh(mesh), segmentation.face_labels, refs);
      out["rand_index"] = m.rand_index;  // 1 - RI, as the benchmark reports it
      out["hamming"] = m.hamming;
      out["cut_discrepancy"] = m.cut_discrepancy_defined() ? Json(m.cut_discrepancy) : Json(nullptr);
    }
    std::cout << out.dump(2) << "\n";
  } catch (const Error& e) {
    std::cerr << "segment_and_score: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
