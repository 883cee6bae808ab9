#include "harness/evaluation/benchmark_run.h"

#include "algorithms/errors.h"
#include "algorithms/mesh_io.h"
#include "algorithms/parallel.h"
#include "algorithms/progress.h"
#include "algorithms/random.h"
#include "harness/evaluation/reports_bridge.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>

namespace fs = std::filesystem;

namespace randcuts {

std::vector<int> parse_model_list(const std::string& text) {
  std::vector<int> out;
  for (const std::string& item : split_list(text)) {
    const auto dash = item.find('-');
    auto num = [&](const std::string& s) {
      int v = 0;
      const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
      if (ec != std::errc() || p != s.data() + s.size()) throw InvalidArgumentError("--models: bad model id '" + s + "'");
      return v;
    };
    if (dash == std::string::npos) {
      out.push_back(num(item));
    } else {
      for (int i = num(item.substr(0, dash)); i <= num(item.substr(dash + 1)); ++i) out.push_back(i);
    }
  }
  return out;
}

std::set<ReferenceRow> parse_reference_rows(const std::string& text) {
  std::set<ReferenceRow> references;
  if (text == "off") return references;
  for (const std::string& r : split_list(text)) {
    if (r == "human") references.insert(ReferenceRow::Human);
    else if (r == "none") references.insert(ReferenceRow::None);
    else if (r == "every") references.insert(ReferenceRow::Every);
    else throw InvalidArgumentError("--references: unknown row '" + r + "' (human, none, every or off)");
  }
  return references;
}

BenchmarkRunResult run_benchmark(const Registry& registry, const BenchmarkRunOptions& opt,
                                 const std::atomic<bool>* stop) {
  const auto t0 = Clock::now();
  const OptionValues& values = opt.method;
  registry.validate(values);
  const std::string label = opt.label.empty() ? values.method() : opt.label;
  PartitionOptions sampling = opt.sampling;
  sampling.threads = 1;  // parallelism is across models
  SegmentPipelineOptions seg_options = opt.segmentation;
  seg_options.sampling = sampling;
  const PsbDataset ds = load_psb(opt.psb);
  std::vector<const PsbModel*> models;
  if (opt.models.empty()) {
    for (const auto& m : ds.models) models.push_back(&m);
  } else {
    for (int id : opt.models) {
      const PsbModel* m = ds.find(id);
      if (!m) throw InvalidArgumentError("--models: model " + std::to_string(id) + " is not in " + ds.root);
      models.push_back(m);
    }
  }
  if (opt.limit > 0 && static_cast<int>(models.size()) > opt.limit) models.resize(opt.limit);
  for (const PsbModel* m : models) target_segments(ds, m->id, opt.counts);  // validate before starting

  // Everything that decides a method row; a cached row with another config is recomputed.
  const Json method_record = method_json(values);
  Json config = {{"method", method_record},
                 {"samples", sampling.samples},
                 {"seed", sampling.seed},
                 {"weighting", to_string(sampling.weighting)},
                 {"counts", opt.counts},
                 {"max_segments", seg_options.max_segments},
                 {"max_faces", seg_options.max_faces},
                 {"auto_rule", auto_rule_json(seg_options.auto_rule)},
                 {"prefix_metrics", seg_options.prefix_labels},
                 {"refine_band", seg_options.refine_band},
                 {"revision", git_revision()}};
  if (is_counts_file(opt.counts)) config["counts_sha256"] = sha256_file(opt.counts);
  const std::string config_hash = sha256_hex(config.dump()).substr(0, 16);
  const fs::path out(opt.out);
  fs::create_directories(out / "seg" / label);
  auto result_path = [&](const std::string& row, int id) {
    return out / "results" / row / (std::to_string(id) + ".json");
  };
  auto cached = [&](const std::string& row, int id, const std::string& want) {
    return json_file_has(result_path(row, id).string(), "config", want);
  };
  auto save = [&](const std::string& row, const ModelResult& r, const std::string& cfg) {
    Json j = model_result_json(r);
    j["config"] = cfg;
    write_json_file(result_path(row, r.id).string(), j);
  };

  std::mutex io;
  double work_seconds = 0;
  bool interrupted = false;
  const int total = static_cast<int>(models.size());
  const int jobs = std::min(resolve_threads(opt.jobs), std::max(total, 1));
  std::string reference_names;
  for (ReferenceRow r : opt.references) reference_names += (reference_names.empty() ? "" : ",") + to_string(r);
  ProgressLog progress(total);
  std::cerr << "eval: " << total << " models, rows: " << (opt.references_only ? "" : label + " ")
            << (reference_names.empty() ? "no references" : reference_names) << ", " << jobs << " jobs -> "
            << out.string() << "\n";
  parallel_for_prefix(
      total, jobs,
      [&](int, int64_t index) {
        const PsbModel& pm = *models[index];
        const auto start = Clock::now();
        std::vector<std::pair<std::string, bool>> todo;  // (row, is reference)
        for (ReferenceRow r : opt.references) {
          if (!cached(to_string(r), pm.id, "reference")) todo.emplace_back(to_string(r), true);
        }
        if (!opt.references_only && !cached(label, pm.id, config_hash)) todo.emplace_back(label, false);
        std::string status = "cached";
        if (!todo.empty()) {
          const LoadedModel model = load_model(pm);
          for (const auto& [row, is_reference] : todo) {
            if (is_reference) {
              const ReferenceRow rr = row == "Human" ? ReferenceRow::Human : row == "None" ? ReferenceRow::None
                                                                                          : ReferenceRow::Every;
              save(row, evaluate_reference(model, rr), "reference");
              continue;
            }
            SegmentPipelineOptions o = seg_options;
            o.num_segments = target_segments(ds, pm.id, opt.counts);
            o.sampling.seed = derive_seed(sampling.seed, static_cast<uint64_t>(pm.id));
            try {
              const ModelResult r = evaluate_method(model, registry, values, label, o,
                                                    (out / "seg" / label / (std::to_string(pm.id) + ".seg")).string(),
                                                    stop);
              save(row, r, config_hash);
              char buf[96];
              std::snprintf(buf, sizeof buf, "K %d->%d RI %.3f %.1f s", o.num_segments, r.segments,
                            r.metrics.rand_index, r.seconds);
              status = buf;
            } catch (const InterruptedError&) {
              std::lock_guard<std::mutex> lock(io);
              interrupted = true;
              return;
            }
          }
          if (status == "cached") status = "references";
        }
        const double secs = seconds_since(start);
        char what[160];
        std::snprintf(what, sizeof what, "%3d %-9s %s", pm.id, pm.category.c_str(), status.c_str());
        std::lock_guard<std::mutex> lock(io);
        work_seconds += secs;
        progress.finished(what);
      },
      stop);
  interrupted = interrupted || (stop && stop->load());

  // Gather every finished row of the selected models: this method, then the
  // other methods evaluated into the same folder, then the reference rows.
  std::vector<ModelResult> results;
  std::vector<std::string> rows;
  if (!opt.references_only) rows.push_back(label);
  std::vector<std::string> others;
  if (fs::is_directory(out / "results")) {
    for (const auto& d : fs::directory_iterator(out / "results")) {
      const std::string name = d.path().filename().string();
      if (name != label && name != "Human" && name != "None" && name != "Every") others.push_back(name);
    }
  }
  std::sort(others.begin(), others.end());
  rows.insert(rows.end(), others.begin(), others.end());
  for (ReferenceRow r : {ReferenceRow::Human, ReferenceRow::None, ReferenceRow::Every}) {
    if (fs::is_directory(out / "results" / to_string(r))) rows.push_back(to_string(r));
  }
  for (const auto& row : rows) {
    const bool reference = row == "Human" || row == "None" || row == "Every";
    for (const PsbModel* m : models) {
      const fs::path p = result_path(row, m->id);
      if (!fs::exists(p)) continue;
      const Json j = Json::parse(read_file(p.string()));
      // This method's rows must match this run's configuration; other rows are reported as they were computed.
      if (row == label && !opt.references_only && j.value("config", "") != config_hash) continue;
      if (reference && j.value("config", "") != "reference") continue;
      results.push_back(model_result_from_json(j));
    }
  }
  const std::vector<SummaryRow> summary = summarize(results);
  write_file_atomic((out / "per_mesh.csv").string(), per_model_csv(results));
  write_file_atomic((out / "summary.csv").string(), summary_csv(summary));
  Json meta = provenance_json(opt.command_line, registry);
  meta["command"] = "eval";
  meta["dataset"] = {{"root", ds.root}, {"models_selected", total}, {"counts", opt.counts}};
  meta["method"] = method_record;
  meta["label"] = label;
  meta["config"] = config;
  meta["config_hash"] = config_hash;
  meta["rows"] = rows;
  meta["interrupted"] = interrupted;
  meta["timings_seconds"] = {{"wall", seconds_since(t0)}, {"model_work", work_seconds}};
  write_json_file((out / "eval.json").string(), meta);
  BenchmarkRunResult result;
  result.interrupted = interrupted;
  result.models = total;
  result.outputs = {{"per-mesh metrics", (out / "per_mesh.csv").string()},
                    {"summary", (out / "summary.csv").string()},
                    {"run metadata", (out / "eval.json").string()},
                    {"segmentations", (out / "seg" / label).string()}};
  if (render_table("eval_summary.py", (out / "summary.csv").string(), (out / "summary.md").string())) {
    result.outputs.emplace_back("summary table", (out / "summary.md").string());
  }
  return result;
}

}  // namespace randcuts
