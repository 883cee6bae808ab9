// `randcuts eval`: a method over every model of a PSB folder, with the
// benchmark's reference rows, resumable through per-model result files.
#include "algorithms/errors.h"
#include "algorithms/mesh_io.h"
#include "algorithms/parallel.h"
#include "algorithms/random.h"
#include "harness/cli.h"
#include "harness/cli_common.h"
#include "harness/cli_state.h"
#include "harness/evaluation.h"
#include "harness/progress.h"
#include "harness/reports_bridge.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <set>

namespace fs = std::filesystem;

namespace randcuts {

namespace {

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

}  // namespace

void add_eval_command(CLI::App& app) {
  struct Args {
    std::string psb, out, label, counts = "by-model", models, references = "human,none,every";
    int limit = 0, jobs = 0;
    bool references_only = false;
    MethodArgs method;
    SamplingArgs sampling;
    SegmentationArgs segmentation;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("eval", "evaluate a method on a Princeton Segmentation Benchmark folder");
  cmd->add_option("psb", a->psb, "benchmark folder (MeshsegBenchmark-1.0 layout)")->required();
  cmd->add_option("--out", a->out, "output folder (results are resumed from it)")->required();
  add_method_options(*cmd, a->method);
  cmd->add_option("--label", a->label, "row name for the method (default: the method name)");
  add_sampling_options(*cmd, a->sampling);
  add_segmentation_options(*cmd, a->segmentation);
  cmd->add_option("--counts", a->counts, "segment counts: by-model, by-category, by-dataset, auto or a number")
      ->capture_default_str();
  cmd->add_option("--models", a->models, "model ids to evaluate, e.g. 1,2,21-30 (default: all)");
  cmd->add_option("--limit", a->limit, "evaluate only the first N selected models");
  cmd->add_option("--references", a->references, "reference rows: any of human,none,every, or 'off'")
      ->capture_default_str();
  cmd->add_flag("--references-only", a->references_only, "compute only the reference rows");
  cmd->add_option("--jobs", a->jobs, "models evaluated in parallel (0 = all cores); results do not depend on it")
      ->capture_default_str();
  cmd->callback([a] {
    const auto t0 = Clock::now();
    const Registry& registry = builtin_registry();
    const OptionValues values = a->method.resolve(registry);
    const std::string label = a->label.empty() ? values.method() : a->label;
    PartitionOptions sampling = a->sampling.options();
    sampling.threads = 1;  // parallelism is across models
    SegmentPipelineOptions seg_options = a->segmentation.options(sampling, DualGraphOptions{});
    std::set<ReferenceRow> references;
    if (a->references != "off") {
      for (const std::string& r : split_list(a->references)) {
        if (r == "human") references.insert(ReferenceRow::Human);
        else if (r == "none") references.insert(ReferenceRow::None);
        else if (r == "every") references.insert(ReferenceRow::Every);
        else throw InvalidArgumentError("--references: unknown row '" + r + "' (human, none, every or off)");
      }
    }
    const PsbDataset ds = load_psb(a->psb);
    std::vector<const PsbModel*> models;
    if (a->models.empty()) {
      for (const auto& m : ds.models) models.push_back(&m);
    } else {
      for (int id : parse_model_list(a->models)) {
        const PsbModel* m = ds.find(id);
        if (!m) throw InvalidArgumentError("--models: model " + std::to_string(id) + " is not in " + ds.root);
        models.push_back(m);
      }
    }
    if (a->limit > 0 && static_cast<int>(models.size()) > a->limit) models.resize(a->limit);
    for (const PsbModel* m : models) target_segments(ds, m->id, a->counts);  // validate before starting

    // Everything that decides a method row; a cached row with another config is recomputed.
    Json config = {{"method", method_json(values)},
                   {"samples", sampling.samples},
                   {"seed", sampling.seed},
                   {"weighting", to_string(sampling.weighting)},
                   {"counts", a->counts},
                   {"max_segments", seg_options.max_segments},
                   {"max_faces", seg_options.max_faces},
                   {"auto_growth", seg_options.auto_rule.cost_growth},
                   {"revision", git_revision()}};
    const std::string config_hash = sha256_hex(config.dump()).substr(0, 16);
    const fs::path out(a->out);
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
    const int jobs = std::min(resolve_threads(a->jobs), std::max(total, 1));
    ProgressLog progress(total);
    std::cerr << "eval: " << total << " models, rows: " << (a->references_only ? "" : label + " ")
              << a->references << ", " << jobs << " jobs -> " << out.string() << "\n";
    parallel_for_prefix(
        total, jobs,
        [&](int, int64_t index) {
          const PsbModel& pm = *models[index];
          const auto start = Clock::now();
          std::vector<std::pair<std::string, bool>> todo;  // (row, is reference)
          for (ReferenceRow r : references) {
            if (!cached(to_string(r), pm.id, "reference")) todo.emplace_back(to_string(r), true);
          }
          if (!a->references_only && !cached(label, pm.id, config_hash)) todo.emplace_back(label, false);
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
              o.num_segments = target_segments(ds, pm.id, a->counts);
              o.sampling.seed = derive_seed(sampling.seed, static_cast<uint64_t>(pm.id));
              try {
                const ModelResult r = evaluate_method(model, registry, values, label, o,
                                                      (out / "seg" / label / (std::to_string(pm.id) + ".seg")).string(),
                                                      &interrupt_flag());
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
        &interrupt_flag());
    interrupted = interrupted || interrupt_flag().load();

    // Gather every finished row of the selected models: this method, then the
    // other methods evaluated into the same folder, then the reference rows.
    std::vector<ModelResult> results;
    std::vector<std::string> rows;
    if (!a->references_only) rows.push_back(label);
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
        if (row == label && !a->references_only && j.value("config", "") != config_hash) continue;
        if (reference && j.value("config", "") != "reference") continue;
        results.push_back(model_result_from_json(j));
      }
    }
    const std::vector<SummaryRow> summary = summarize(results);
    write_file_atomic((out / "per_mesh.csv").string(), per_model_csv(results));
    write_file_atomic((out / "summary.csv").string(), summary_csv(summary));
    Json meta = provenance_json(command_line());
    meta["command"] = "eval";
    meta["dataset"] = {{"root", ds.root}, {"models_selected", total}, {"counts", a->counts}};
    meta["method"] = method_json(values);
    meta["label"] = label;
    meta["config"] = config;
    meta["config_hash"] = config_hash;
    meta["rows"] = rows;
    meta["interrupted"] = interrupted;
    meta["timings_seconds"] = {
        {"wall", seconds_since(t0)},
        {"model_work", work_seconds}};
    write_json_file((out / "eval.json").string(), meta);
    std::vector<std::pair<std::string, std::string>> outputs = {
        {"per-mesh metrics", (out / "per_mesh.csv").string()},
        {"summary", (out / "summary.csv").string()},
        {"run metadata", (out / "eval.json").string()},
        {"segmentations", (out / "seg" / label).string()}};
    if (render_table("eval_summary.py", (out / "summary.csv").string(), (out / "summary.md").string())) {
      outputs.emplace_back("summary table", (out / "summary.md").string());
    }
    print_outputs(outputs);
    command_exit_code() = finish_status(interrupted);
  });
}

}  // namespace randcuts
