// randomization (§5, §8): the paper's open questions as settings of the same
// methods — randomized edge weights, randomized K, randomized s, mixtures —
// each scored on the stability experiments (noise, pose) and on agreement
// with the benchmark's humans.
#include "algorithms/errors.h"
#include "algorithms/options.h"
#include "harness/experiments/common.h"

#include <set>

namespace randcuts {

std::vector<MethodSetting> randomization_settings(bool full) {
  std::vector<MethodSetting> s = {
      {"mincut", "mincut", {}},
      {"mincut+edge-noise-0.3", "mincut", {{"weight_noise", "0.3"}}},
      {"mincut+s-in-[0.02,0.1]", "mincut", {{"s", "0.02"}, {"s_max", "0.1"}}},
      {"kmeans+k-in-[5,15]", "kmeans", {{"k", "5"}, {"k_max", "15"}}},
      {"hierarchical+k-in-[5,15]", "hierarchical", {{"k", "5"}, {"k_max", "15"}}},
      {"mixture", "mixture", {}},
  };
  if (full) {
    s.push_back({"mincut+edge-noise-1.0", "mincut", {{"weight_noise", "1"}}});
    s.push_back({"kmeans", "kmeans", {}});
    s.push_back({"hierarchical", "hierarchical", {}});
  }
  return s;
}

Experiment randomization_experiment() {
  Experiment e;
  e.name = "randomization";
  e.description = "randomized edge weights, K, s and mixtures of methods, on noise and pose stability and on "
                  "benchmark agreement (paper sections 5 and 8)";
  e.plan = [](const ExperimentOptions& o) {
    ExperimentPlan plan;
    std::vector<MethodSetting> settings = randomization_settings(o.full);
    if (!o.methods.empty()) {  // --methods picks settings by label
      std::vector<MethodSetting> chosen;
      for (const auto& name : o.methods) {
        bool found = false;
        for (const auto& s : settings) {
          if (s.label == name) {
            chosen.push_back(s);
            found = true;
          }
        }
        if (!found) throw InvalidArgumentError("randomization: unknown setting '" + name + "'");
      }
      settings = chosen;
    }
    const int samples = o.full ? 400 : 100, noise_seeds = o.full ? 5 : 2, top = 5;
    const double sigma = 0.1;
    Json labels = Json::array();
    for (const auto& s : settings) {
      Json ov = Json::object();
      for (const auto& [k, v] : s.overrides) ov[k] = v;
      labels.push_back({{"label", s.label}, {"method", s.method}, {"options", ov}});
    }
    plan.settings = {{"settings", labels}, {"samples", samples}, {"noise_sigma", sigma}, {"noise_seeds", noise_seeds}};
    std::vector<std::string> noise_meshes = {embedded_mesh("elephant.off")};
    if (!psb_mesh(o, 281).empty()) noise_meshes.push_back(psb_mesh(o, 281));  // the armadillo's symmetric chest
    plan.inputs["meshes"] = Json::array();
    for (const auto& p : noise_meshes) plan.inputs["meshes"].push_back(file_record(p));
    std::vector<std::string> horse;
    if (!o.poses_dir.empty()) {
      horse = pose_files(o.poses_dir, "horse");
      if (horse.size() > (o.full ? 5u : 2u)) horse.resize(o.full ? 5 : 2);
    }
    const std::vector<int> psb_ids = o.full ? std::vector<int>{1, 2, 81, 82, 181, 182, 281, 282, 381, 382, 101, 61}
                                            : std::vector<int>{1, 281};
    for (const auto& s : settings) {
      for (const auto& path : noise_meshes) {
        const std::string key = "rand-noise|" + s.label + "|" + path + "|" + std::to_string(samples) + "|" +
                                std::to_string(noise_seeds) + "|" + std::to_string(o.seed);
        ExperimentUnit u;
        u.key = key;
        u.label = s.label + ": noise on " + path;
        u.run = [=] {
          const PreparedMesh& clean = prepared_mesh(path, 2000);
          const uint64_t seed = unit_seed(o.seed, key);
          const PartitionResult pf0 = partition_of(*o.registry, clean, s, samples, seed, o.threads);
          std::vector<ExperimentRow> rows;
          for (int ns = 0; ns < noise_seeds; ++ns) {
            const uint64_t noise_seed = derive_seed(seed, 1000 + ns);
            auto noisy = prepared_from(clean.name, add_vertex_noise(clean.mesh, sigma, mean_edge_length(clean.graph), noise_seed));
            const PartitionResult pf = partition_of(*o.registry, *noisy, s, samples, seed, o.threads);
            rows.push_back({clean.name, s.label, "noise sigma=0.1", sigma, noise_seed, "pf_correlation",
                            weighted_correlation(pf.value, pf0.value, clean.graph.edge_length)});
          }
          // Self-consistency: two independent runs on the clean mesh.
          const PartitionResult again = partition_of(*o.registry, clean, s, samples, derive_seed(seed, 7), o.threads);
          rows.push_back({clean.name, s.label, "rerun", std::numeric_limits<double>::quiet_NaN(), seed,
                          "pf_correlation", weighted_correlation(again.value, pf0.value, clean.graph.edge_length)});
          return rows;
        };
        plan.units.push_back(std::move(u));
      }
      if (horse.size() >= 2) {
        std::string key = "rand-pose|" + s.label + "|" + std::to_string(samples) + "|" + std::to_string(o.seed);
        for (const auto& f : horse) key += "|" + f;
        ExperimentUnit u;
        u.key = key;
        u.label = s.label + ": horse poses";
        u.run = [=] {
          const uint64_t seed = unit_seed(o.seed, key);
          std::vector<PartitionResult> pf;
          std::vector<std::vector<ConsistentCut>> cuts;
          const DualGraph* g0 = nullptr;
          for (const auto& f : horse) {
            const PreparedMesh& pm = prepared_mesh(f, 0);
            g0 = g0 ? g0 : &pm.graph;
            pf.push_back(partition_of(*o.registry, pm, s, samples, seed, o.threads));
            cuts.push_back(most_consistent_cuts(pm.graph, pf.back(), top));
          }
          std::vector<ExperimentRow> rows;
          for (size_t i = 0; i < pf.size(); ++i) {
            for (size_t j = i + 1; j < pf.size(); ++j) {
              const std::string setting = "poses " + std::to_string(i) + "|" + std::to_string(j);
              rows.push_back({"horse", s.label, setting, double(i * 100 + j), seed, "pf_correlation",
                              weighted_correlation(pf[i].value, pf[j].value, g0->edge_length)});
              rows.push_back({"horse", s.label, setting, double(i * 100 + j), seed, "top_cut_agreement",
                              cut_list_agreement(cuts[i], cuts[j])});
            }
          }
          return rows;
        };
        plan.units.push_back(std::move(u));
      }
      for (int id : psb_ids) {
        if (psb_mesh(o, id).empty()) continue;
        const std::string key = "rand-psb|" + s.label + "|" + std::to_string(id) + "|" + std::to_string(samples) + "|" +
                                std::to_string(o.seed);
        ExperimentUnit u;
        u.key = key;
        u.label = s.label + ": PSB model " + std::to_string(id);
        u.run = [=] {
          std::vector<ExperimentRow> rows = psb_agreement_rows(o, id, s, samples, unit_seed(o.seed, key));
          rows.pop_back();  // the Human row is the same for every setting
          return rows;
        };
        plan.units.push_back(std::move(u));
      }
    }
    return plan;
  };
  return e;
}

}  // namespace randcuts
