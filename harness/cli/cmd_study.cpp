// `randcuts study`: the 2009 benchmark study (every method of a study plan
// with that study's protocol) into one eval folder, then its figures and
// tables and a viewer page with every method side by side
// (harness/evaluation/study.h).
#include "algorithms/framework/errors.h"
#include "algorithms/framework/options.h"
#include "algorithms/sampling/parallel.h"
#include "harness/cli/cli.h"
#include "harness/cli/cli_common.h"
#include "harness/cli/cli_state.h"
#include "harness/cli/view_page.h"
#include "harness/evaluation/study.h"

#include <filesystem>
#include <iostream>

namespace randcuts {

void add_study_command(CLI::App& app, Registry& registry) {
  struct Args {
    std::string psb, out, plan, methods, models, shard = "1/1";
    std::vector<std::string> merge;
    int limit = 0, jobs = 0, view_model = 1;
    bool quiet = false, no_report = false;
    SamplingArgs sampling;
    SegmentationArgs segmentation;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "study", "the 2009 benchmark study: every method of a study plan with its protocol, then figures and tables");
  cmd->add_option("psb", a->psb, "benchmark folder (MeshsegBenchmark-1.0 layout)")->required();
  cmd->add_option("--out", a->out, "output folder (an eval folder; results are resumed from it)")->required();
  cmd->add_option("--plan", a->plan,
                  "study plan (JSON list of {label, name, paper, method, options, counts, max_faces}; default: the "
                  "2009 study, harness/evaluation/studies/psb-2009.json)");
  cmd->add_option("--methods", a->methods, "evaluate only these labels of the plan, e.g. randomized-cuts,kmeans");
  add_sampling_options(*cmd, a->sampling);
  add_segmentation_options(*cmd, a->segmentation);
  cmd->remove_option(cmd->get_option("--segments"));  // K comes from each method's protocol in the plan
  cmd->add_option("--models", a->models, "model ids to evaluate, e.g. 1,2,21-30 (default: all)");
  cmd->add_option("--limit", a->limit, "evaluate only the first N selected models");
  cmd->add_option("--jobs", a->jobs, "models evaluated in parallel (0 = all cores); results do not depend on it")
      ->capture_default_str();
  cmd->add_option("--shard", a->shard, "evaluate only shard i of n (i/n) of the models, into its own --out")
      ->capture_default_str();
  cmd->add_option("--merge", a->merge, "combine these shard folders into --out, then report");
  cmd->add_option("--view-model", a->view_model, "the model of the side-by-side viewer page (0 = none)")
      ->capture_default_str();
  cmd->add_flag("--no-report", a->no_report, "skip the figures and tables (reports/study.py)");
  add_quiet_option(*cmd, a->quiet);
  cmd->callback([a, &registry] {
    StudyOptions s;
    BenchmarkRunOptions& o = s.base;
    o.dataset = a->psb;
    o.format = "psb";
    o.out = a->out;
    o.quiet = a->quiet;
    o.sampling = a->sampling.options();
    o.segmentation = a->segmentation.options(o.sampling, DualGraphOptions{});
    o.models = a->models;
    o.limit = a->limit;
    o.jobs = a->jobs;
    const ShardArg shard = parse_shard(a->shard);
    o.shard_index = shard.index;
    o.shard_count = shard.count;
    o.merge = a->merge;
    o.command_line = command_line();
    s.plan = a->plan;
    for (std::string& l : split_list(a->methods)) {
      if (!l.empty()) s.labels.push_back(std::move(l));
    }
    s.report = !a->no_report;
    // Problems with the plan come before any work.
    load_study_plan(s.plan.empty() ? default_study_plan_path() : s.plan, registry);
    if (check_arguments_only()) {
      load_psb(o.dataset);
      return;
    }
    ensure_writable_directory(o.out);
    const StudyResult r = run_study(registry, s, &interrupt_flag());
    command_exit_code() = finish_status(r.interrupted);
    std::vector<std::pair<std::string, std::string>> outputs = r.outputs;
    const bool final_folder = o.shard_count == 1 || !o.merge.empty();
    if (!r.interrupted && final_folder && a->view_model > 0 && !viewer_template_path().empty()) {
      ViewOptions v;
      v.results = o.out;
      v.model = std::to_string(a->view_model);
      try {
        const std::string page =
            (std::filesystem::path(o.out) / "report" / ("model-" + v.model + ".html")).string();
        const Json data = gather_view_data(v, registry);
        ensure_parent_directory(page);
        write_file_atomic(page, view_page(data));
        outputs.emplace_back("every method side by side, model " + v.model, page);
      } catch (const Error& e) {
        std::cerr << "randcuts: note: no viewer page: " << e.what() << "\n";
      }
    }
    print_outputs(outputs);
    if (!r.missing.empty()) {
      std::cerr << "randcuts: study --merge: results missing in the shard folders: ";
      for (size_t i = 0; i < r.missing.size(); ++i) std::cerr << (i ? "; " : "") << r.missing[i];
      std::cerr << "\n";
      command_exit_code() = 1;
    }
  });
}

}  // namespace randcuts
