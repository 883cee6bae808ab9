// noise (§6.4, Fig. 10): vertices moved in a random direction by a Gaussian
// of σ x the mean edge length; stability of the partition function and of
// the segmentation against the clean mesh (same connectivity). The noisy
// meshes are sampled with independent seeds and compared with the re-run
// baseline (the clean mesh sampled again with those seeds), so perturbation
// can be told from sampling noise; the same-seed comparison is kept as its
// own setting.
#include "algorithms/framework/errors.h"
#include "harness/experiments/common.h"
#include "harness/experiments/settings.h"
#include "algorithms/segmentation/metrics.h"

#include <limits>

namespace randcuts {

namespace {
std::vector<std::string> default_meshes(const ExperimentOptions& o) {
  std::vector<std::string> out = {embedded_mesh("elephant.off")};
  const std::vector<int> ids = o.full ? std::vector<int>{1, 81, 161, 281, 381} : std::vector<int>{1};
  for (int id : ids) {
    const std::string p = psb_mesh(o, id);
    if (!p.empty()) out.push_back(p);
  }
  return out;
}
}  // namespace

Experiment noise_experiment() {
  Experiment e;
  e.name = "noise";
  e.description = "partition-function correlation and segmentation agreement under vertex noise (paper Fig. 10)";
  e.plan = [](const ExperimentOptions& o) {
    ExperimentPlan plan;
    const std::vector<double> sigmas = {0, 0.025, 0.05, 0.1, 0.2, 0.4};
    const int noise_seeds = o.full ? 5 : 2;
    const int faces = 4000, samples = 400;
    const std::vector<std::string> meshes = o.meshes.empty() ? default_meshes(o) : o.meshes;
    const std::vector<MethodSetting> methods =
        method_settings(o, o.full ? std::vector<std::string>{"mincut", "kmeans", "hierarchical"}
                                  : std::vector<std::string>{"mincut"});
    plan.settings = {{"sigmas", sigmas}, {"noise_seeds", noise_seeds}, {"faces", faces}, {"samples", samples},
                     {"noise", "each vertex moves along a uniformly random direction by N(0, sigma * mean edge length)"},
                     {"correlation", "Pearson, weighted by the clean mesh's edge lengths"},
                     {"seeds", "sigma=S: the noisy mesh sampled with an independent seed per noise seed; "
                               "'same-seed sigma=S': with the clean mesh's seed; 'rerun': the clean mesh "
                               "with those independent seeds (the sampling-noise baseline)"}};
    plan.inputs["meshes"] = Json::array();
    for (const auto& p : meshes) plan.inputs["meshes"].push_back(file_record(p));
    for (const auto& path : meshes) {
      for (const auto& m : methods) {
        const int k = segments_for(o, path);
        const std::string id = "noise|" + path + "|" + m.label + "|" + std::to_string(noise_seeds) + "|" +
                               std::to_string(k) + "|" + std::to_string(o.seed);
        ExperimentUnit u;
        u.key = id + "|rerun-baseline" + setting_key_suffix(m);  // the seed stays that of `id`
        u.label = m.label + " on " + path;
        u.run = [=] {
          const PreparedMesh& clean = prepared_mesh(path, faces);
          const uint64_t seed = unit_seed(o.seed, id);
          const PartitionResult pf0 = partition_of(*o.registry, clean, m, samples, seed, o.threads);
          const std::vector<int> seg0 = segmentation_of(*o.registry, clean, m, k, samples, seed, o.threads);
          const MetricMesh metric(clean.mesh);
          const double edge = mean_edge_length(clean.graph);
          std::vector<ExperimentRow> rows;
          auto add = [&](const std::string& setting, double x, uint64_t row_seed, const PartitionResult& pf,
                         const std::vector<int>& seg) {
            const SegmentationMetrics sm = compare_segmentations(metric, seg, seg0);
            rows.push_back({clean.name, m.label, setting, x, row_seed, "pf_correlation",
                            weighted_correlation(pf.value, pf0.value, clean.graph.edge_length)});
            rows.push_back({clean.name, m.label, setting, x, row_seed, "rand_index", sm.rand_index});
            rows.push_back({clean.name, m.label, setting, x, row_seed, "cut_discrepancy", sm.cut_discrepancy});
          };
          for (double sigma : sigmas) {
            for (int ns = 0; ns < (sigma == 0 ? 1 : noise_seeds); ++ns) {
              const uint64_t noise_seed = derive_seed(seed, 1000 + ns);
              // An independent sampling seed per noise seed: the comparison a
              // user makes (sigma = 0 is the re-run baseline itself).
              const uint64_t rerun_seed = derive_seed(seed, 2000 + ns);
              auto noisy = prepared_from(clean.name, add_vertex_noise(clean.mesh, sigma, edge, noise_seed));
              if (noisy->graph.num_arcs() != clean.graph.num_arcs()) {
                throw InvalidArgumentError("noise changed the connectivity");  // cannot happen: same faces
              }
              const std::string setting = "sigma=" + format_double(sigma);
              const PreparedMesh& mesh = sigma == 0 ? clean : *noisy;  // the clean one is memoized
              add(setting, sigma, noise_seed, partition_of(*o.registry, mesh, m, samples, rerun_seed, o.threads),
                  segmentation_of(*o.registry, mesh, m, k, samples, rerun_seed, o.threads));
              if (sigma == 0) continue;  // the same seed on the same mesh: identical
              // The same sampling seed as the clean mesh: differences come from the geometry alone.
              add("same-seed " + setting, sigma, noise_seed,
                  partition_of(*o.registry, *noisy, m, samples, seed, o.threads),
                  segmentation_of(*o.registry, *noisy, m, k, samples, seed, o.threads));
            }
          }
          // The re-run baseline: the clean mesh again with each independent seed.
          for (int ns = 0; ns < noise_seeds; ++ns) {
            const uint64_t rerun_seed = derive_seed(seed, 2000 + ns);
            add("rerun", std::numeric_limits<double>::quiet_NaN(), rerun_seed,
                partition_of(*o.registry, clean, m, samples, rerun_seed, o.threads),
                segmentation_of(*o.registry, clean, m, k, samples, rerun_seed, o.threads));
          }
          return rows;
        };
        plan.units.push_back(std::move(u));
      }
    }
    plan.settings["settings"] = settings_json(methods);
    return plan;
  };
  return e;
}

}  // namespace randcuts
