// `randcuts run`: the main job of the README's Quick start.
#include "algorithms/framework/errors.h"
#include "algorithms/io/mesh_io.h"
#include "algorithms/sampling/parallel.h"
#include "datasets/psb.h"
#include "harness/cli/checkpoint.h"
#include "harness/cli/cli.h"
#include "harness/cli/cli_common.h"
#include "harness/cli/cli_state.h"
#include "harness/cli/view_page.h"
#include "algorithms/io/outputs.h"
#include "algorithms/segmentation/pipeline.h"
#include "algorithms/framework/progress.h"

#include <filesystem>
#include <iostream>
#include <optional>

namespace randcuts {

void add_run_command(CLI::App& app, Registry& registry) {
  struct Args {
    std::string mesh, out;
    int top = 10;
    GraphArgs graph;
    MethodArgs method;
    SamplingArgs sampling;
    SegmentationArgs segmentation;
    bool quiet = false;
    bool no_view = false;
    int display_faces = kDefaultDisplayFaces;
    bool no_checkpoint = false;
    MultiResolutionArgs multires;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "run", "the whole pipeline on one mesh: partition function, most consistent cuts, segmentation");
  cmd->add_option("mesh", a->mesh, "mesh file")->required();
  cmd->add_option("--out", a->out, "output folder")->required();
  cmd->add_option("--top", a->top, "most consistent cuts to report")->capture_default_str();
  add_method_options(*cmd, a->method);
  add_sampling_options(*cmd, a->sampling);
  add_segmentation_options(*cmd, a->segmentation);
  add_graph_options(*cmd, a->graph);
  add_multiresolution_options(*cmd, a->multires);
  add_quiet_option(*cmd, a->quiet);
  add_checkpoint_option(*cmd, a->no_checkpoint);
  cmd->add_flag("--no-view", a->no_view, "do not write view.html (the interactive viewer page)");
  add_display_faces_option(*cmd, a->display_faces);
  cmd->callback([a, &registry] {
    const auto t0 = Clock::now();
    const OptionValues values = a->method.resolve(registry);
    a->multires.options();  // bad values fail before the mesh is read
    PartitionOptions sampling = a->sampling.options();
    sampling.track_convergence = true;
    SegmentPipelineOptions seg_options = a->segmentation.options(sampling, a->graph.options());
    ProgressMeter partition_meter(!a->quiet);
    StageLog stages = stage_log(partition_meter, "run");
    const LoadedMesh m = load_mesh(a->mesh, a->graph.options(), &stages);
    const std::string dir = a->out;
    ensure_writable_directory(dir);
    const std::shared_ptr<const CoarseLevel> coarse = coarse_level_for(a->multires, m, stages);
    std::vector<std::pair<std::string, std::string>> outputs;

    // Journals of finished samples and proposals (harness/cli/checkpoint.h),
    // kept until the whole folder is written.
    const bool sampled = registry.get(values.method()).create_segmenter != nullptr;
    std::optional<SampleJournal> sample_journal;
    std::optional<ProposalJournal> proposal_journal;
    if (!a->no_checkpoint && sampled) {
      Json config = sampling_journal_config(m.sha256, values, sampling, a->graph.options(), registry);
      if (coarse) config["multiresolution"] = a->multires.json();
      sample_journal.emplace(dir + "/partition.journal", config);
      std::cerr << sample_journal->resume_note("run", sampling.samples);
      Json proposal_config = proposal_journal_config(m.sha256, values, seg_options.sampling, seg_options.graph,
                                                     seg_options.max_faces, registry);
      proposal_config["decimator"] = to_string(seg_options.decimator);
      proposal_journal.emplace(dir + "/segmentation.journal", proposal_config);
      std::cerr << proposal_journal->resume_note("run");
      seg_options.proposal_cache = &*proposal_journal;
    }

    // 1. Partition function and most consistent cuts on the full mesh.
    sampling.progress = sampling_progress(partition_meter, "run: partition function");
    if (sample_journal) sample_journal->attach(sampling, partition_meter);
    stages.begin("sample");
    const PartitionResult pf = partition_function_of(MeshContext{m.mesh, m.graph}, registry, values, sampling, &interrupt_flag(), coarse);
    partition_meter.finish();
    if (sample_journal) sample_journal->journal().flush();
    stages.begin("write");
    write_partition_csv(dir + "/partition.csv", m.graph, pf.value);
    outputs.emplace_back("partition function", dir + "/partition.csv");
    write_partition_ply(dir + "/partition.ply", m.mesh, m.graph, pf.value);
    outputs.emplace_back("partition function (PLY)", dir + "/partition.ply");
    if (!pf.convergence.empty()) {
      write_convergence_csv(dir + "/convergence.csv", pf.convergence);
      outputs.emplace_back("convergence", dir + "/convergence.csv");
    }
    Json cuts_doc = provenance_json(command_line(), registry);
    cuts_doc["input"] = {{"path", m.path}, {"sha256", m.sha256}};
    cuts_doc["method"] = method_json(values);
    cuts_doc["sampling"] = sampling_json(sampling, pf);
    if (coarse) cuts_doc["multiresolution"] = multiresolution_json(a->multires, coarse.get());
    cuts_doc["cuts"] = cuts_json(m.graph, most_consistent_cuts(m.graph, pf, a->top));
    write_json_file(dir + "/cuts.json", cuts_doc);
    outputs.emplace_back("most consistent cuts", dir + "/cuts.json");

    // 2. Segmentation (section 7.2), unless interrupted already.
    SegmentPipelineResult seg;
    stages.end();  // the segmentation's own stages follow
    if (!pf.interrupted) {
      ProgressMeter segmentation_meter(!a->quiet);
      seg_options.progress = segmentation_progress(segmentation_meter, "run: segmentation");
      StageLog segmentation_stages = stage_log(segmentation_meter, "run: segmentation");
      seg_options.stages = &segmentation_stages;
      seg = segment_mesh(m.mesh, m.graph, registry, values, seg_options, &interrupt_flag());
      segmentation_meter.finish();
      stages.end();
      for (const StageRecord& record : segmentation_stages.records()) stages.add_record(record);
      stages.begin("write");
      write_seg(dir + "/segmentation.seg", seg.face_labels);
      outputs.emplace_back("segmentation", dir + "/segmentation.seg");
      write_segmentation_ply(dir + "/segmentation.ply", m.mesh, seg.face_labels);
      outputs.emplace_back("segmentation (PLY)", dir + "/segmentation.ply");
    } else {
      // No segmentation this time: one left from an earlier run must not pass for this run's.
      std::error_code ignored;
      for (const char* name : {"/segmentation.seg", "/segmentation.ply"}) std::filesystem::remove(dir + name, ignored);
    }
    Json j = provenance_json(command_line(), registry);
    j["command"] = "run";
    j["input"] = mesh_json(m);
    j["method"] = method_json(values);
    j["sampling"] = sampling_json(sampling, pf);
    j["multiresolution"] = multiresolution_json(a->multires, coarse.get());
    j["segmentation"] = segment_pipeline_json(seg_options, seg);
    // The viewer page comes after run.json (it reads it): its time is in the summary line only.
    stages.end();
    j["timings_seconds"] = stage_timings_json(stages, seconds_since(t0));
    j["timings_seconds"]["dual_graph"] = m.graph_seconds;
    j["timings_seconds"]["partition_function"] = pf.seconds;
    j["timings_seconds"]["segmentation"] = seg.seconds();
    j["stages"] = stages_json(stages);
    j["peak_rss_bytes"] = peak_rss_bytes();
    write_json_file(dir + "/run.json", j);
    outputs.emplace_back("run metadata", dir + "/run.json");
    // 3. The viewer page of the folder just written.
    if (!a->no_view) {
      stages.begin("view");
      if (viewer_template_path().empty()) {
        std::cerr << "randcuts: warning: view.html not written: the viewer page was not built (needs Node.js and "
                     "npm; run `npm ci` in viewer/ and rebuild)\n";
      } else {
        ViewOptions view;
        view.results = dir;
        view.mesh = m.path;
        view.display_faces = a->display_faces;
        write_file_atomic(dir + "/view.html", view_page(gather_view_data(view, registry)));
        outputs.emplace_back("viewer page", dir + "/view.html");
      }
    }
    std::cerr << values.method() << ": " << pf.samples_completed << " samples";
    if (pf.samples_resumed > 0) std::cerr << " (" << pf.samples_resumed << " resumed)";
    std::cerr << " in " << pf.seconds << " s; " << seg.num_segments << " segments";
    if (seg.hierarchy.proposals_reused > 0) std::cerr << " (" << seg.hierarchy.proposals_reused << " proposals resumed)";
    std::cerr << "\n";
    stages.end();
    partition_meter.finish();
    print_stage_summary(stages, "run", a->quiet);
    if (sample_journal) {
      if (pf.interrupted || seg.interrupted) {
        std::cerr << "run: finished work kept in " << dir << "/*.journal; the same command continues from it\n";
      } else {
        sample_journal->journal().remove();
        proposal_journal->journal().remove();
      }
    }
    print_outputs(outputs);
    command_exit_code() = finish_status(pf.interrupted || seg.interrupted);
  });
}

}  // namespace randcuts
