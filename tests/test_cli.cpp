// The randcuts binary end to end: help, one-line errors, outputs, interruption.
#include "algorithms/io/mesh_io.h"
#include "algorithms/io/outputs.h"
#include "datasets/psb.h"
#include "datasets/synthetic_shapes.h"
#include "algorithms/framework/provenance.h"
#include "harness/cli/view_page.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace randcuts {
namespace {

using test::run_cli;

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

std::string creature_file(const std::string& dir, int subdivisions = 2) {
  const std::string path = dir + "/creature.off";
  write_off(path, make_voxel_creature(subdivisions).mesh);
  return path;
}

const char* kSubcommands[] = {"info",  "list",    "graph", "partition", "cuts",       "segment", "run",
                              "compare", "field", "transform", "eval",  "experiment", "view",    "submit"};

TEST(Cli, EverySubcommandHasHelp) {
  EXPECT_EQ(run_cli("--help").exit_code, 0);
  for (const char* sub : kSubcommands) {
    const auto r = run_cli(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
}

TEST(Cli, BadInputIsOneLineNamingTheFile) {
  const std::string missing = test::data_path("corpus/missing.off");
  auto r = run_cli("info '" + missing + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "randcuts: error: " + missing + ": cannot open file (No such file or directory)\n");
  const std::string bad = test::data_path("corpus/index_out_of_range.off");
  r = run_cli("partition '" + bad + "' -o /dev/null");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "randcuts: error: " + bad + ":10: face 3 refers to vertex 9 but the file has 4 vertices\n");
  const std::string good = test::data_path("corpus/tetra_comments.off");
  r = run_cli("partition '" + good + "' -m nope -o /dev/null");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1);
  EXPECT_NE(r.err.find("unknown method 'nope'"), std::string::npos);
  r = run_cli("partition '" + good + "' --set s=abc -o /dev/null");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "randcuts: error: option s=abc of method 'mincut' is not a finite number\n");
  r = run_cli("partition '" + good + "' -n 0 -o /dev/null");
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli("partition '" + good + "'");  // missing -o: a usage error is an input error too
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--output is required"), std::string::npos) << r.err;
  r = run_cli("partition '" + good + "' -o /dev/null --no-such-flag");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(Cli, InfoPrintsTheSummaryLine) {
  const std::string path = test::data_path("corpus/open_grid.off");
  const auto r = run_cli("info '" + path + "'");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, path + ": 9 vertices, 8 faces, 16 edges (8 boundary, 0 non-manifold), 1 component, open\n");
  const auto j = run_cli("info --json '" + path + "'");
  EXPECT_EQ(Json::parse(j.out)["boundary_edges"], 8);
}

TEST(Cli, InfoOnSeveralMeshesPrintsJsonLinesAndKeepsGoing) {
  const std::string good = test::data_path("corpus/open_grid.off");
  const std::string dir = test::temp_dir("cli-info-lines");
  const std::string bad = dir + "/bad.off";
  write_file_atomic(bad, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  const auto r = run_cli("info --json '" + good + "' '" + bad + "' '" + good + "'");
  EXPECT_EQ(r.exit_code, 2);  // one mesh failed
  std::vector<Json> lines;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) lines.push_back(Json::parse(line));  // each line is one object
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_TRUE(lines[0]["valid"].get<bool>());
  EXPECT_EQ(lines[0]["faces"], 8);
  EXPECT_FALSE(lines[1]["valid"].get<bool>());
  EXPECT_EQ(lines[1]["path"], bad);
  EXPECT_NE(lines[1]["error"].get<std::string>().find("refers to vertex 7"), std::string::npos) << lines[1].dump();
  EXPECT_TRUE(lines[2]["valid"].get<bool>());
  // Text mode keeps going too: two summary lines, one error line.
  const auto t = run_cli("info '" + good + "' '" + bad + "' '" + good + "'");
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_EQ(count_lines(t.out), 2);
  EXPECT_NE(t.err.find("randcuts: error: " + bad), std::string::npos) << t.err;
}

TEST(Cli, DeprecatedSpellingsStillWorkWithAWarning) {
  const std::string dir = test::temp_dir("cli-deprecated");
  const std::string mesh = creature_file(dir);
  // --iterations = --samples, --json FILE = --meta FILE.
  auto r = run_cli("partition '" + mesh + "' --iterations 20 -o '" + dir + "/old.csv' --json '" + dir + "/old.json'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: --iterations is deprecated"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("warning: --json FILE is deprecated"), std::string::npos) << r.err;
  EXPECT_EQ(Json::parse(read_file(dir + "/old.json"))["sampling"]["samples_completed"], 20);
  r = run_cli("partition '" + mesh + "' -n 20 -o '" + dir + "/new.csv' --meta '" + dir + "/new.json'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("deprecated"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(dir + "/old.csv"), read_file(dir + "/new.csv"));
  // The old cuts form: --json CUTS.json with -o PF.csv and --run-json META.
  r = run_cli("cuts '" + mesh + "' -n 20 --json '" + dir + "/cuts_old.json' -o '" + dir + "/pf_old.csv' --run-json '" +
              dir + "/meta_old.json'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("cuts --json CUTS.json is deprecated"), std::string::npos) << r.err;
  r = run_cli("cuts '" + mesh + "' -n 20 -o '" + dir + "/cuts_new.json' --partition-csv '" + dir +
              "/pf_new.csv' --meta '" + dir + "/meta_new.json'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(dir + "/pf_old.csv"), read_file(dir + "/pf_new.csv"));
  EXPECT_EQ(Json::parse(read_file(dir + "/cuts_old.json"))["cuts"], Json::parse(read_file(dir + "/cuts_new.json"))["cuts"]);
  EXPECT_EQ(Json::parse(read_file(dir + "/meta_new.json"))["command"], "cuts");
  // cuts without an output file is an error, not a silent run.
  r = run_cli("cuts '" + mesh + "' -n 20");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("give the output file with -o"), std::string::npos) << r.err;
  // Both spellings at once is ambiguous.
  r = run_cli("partition '" + mesh + "' -n 5 -o '" + dir + "/x.csv' --meta '" + dir + "/a.json' --json '" + dir + "/b.json'");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(Cli, ListPrintsTheRegistry) {
  const auto r = run_cli("list --json");
  ASSERT_EQ(r.exit_code, 0);
  const Json j = Json::parse(r.out);
  ASSERT_GE(j.size(), 3u);
  EXPECT_EQ(j[0]["name"], "mincut");
  EXPECT_NE(run_cli("list").out.find("--set s=0.05"), std::string::npos);
}

TEST(Cli, PartitionWritesCsvJsonAndPly) {
  const std::string dir = test::temp_dir("cli-partition");
  const std::string mesh = creature_file(dir);
  const auto r = run_cli("partition '" + mesh + "' -n 40 --seed 3 -o '" + dir + "/pf.csv' --meta '" + dir +
                         "/run.json' --ply '" + dir + "/pf.ply' --convergence '" + dir + "/conv.csv'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(dir + "/pf.csv").rfind("v0,v1,value\n", 0), 0u);
  const Json j = Json::parse(read_file(dir + "/run.json"));
  EXPECT_EQ(j["method"]["name"], "mincut");
  EXPECT_EQ(j["method"]["options"]["s"], "0.05");
  EXPECT_EQ(j["sampling"]["seed"], 3);
  EXPECT_EQ(j["sampling"]["samples_completed"], 40);
  EXPECT_EQ(j["input"]["sha256"].get<std::string>().size(), 64u);
  EXPECT_TRUE(j.contains("git_revision"));
  EXPECT_GT(j["timings_seconds"]["sampling"].get<double>(), 0.0);
  EXPECT_EQ(count_lines(read_file(dir + "/conv.csv")), 41);
  EXPECT_TRUE(std::filesystem::file_size(dir + "/pf.ply") > 0);
}

TEST(Cli, ThreadCountDoesNotChangeTheOutput) {
  const std::string dir = test::temp_dir("cli-threads");
  const std::string mesh = creature_file(dir);
  for (const char* m : {"mincut", "kmeans", "hierarchical"}) {
    ASSERT_EQ(run_cli("partition '" + mesh + "' -m " + m + " -n 12 --threads 1 -o '" + dir + "/a.csv'").exit_code, 0);
    ASSERT_EQ(run_cli("partition '" + mesh + "' -m " + m + " -n 12 --threads 2 -o '" + dir + "/b.csv'").exit_code, 0);
    EXPECT_EQ(read_file(dir + "/a.csv"), read_file(dir + "/b.csv")) << m;
  }
}

TEST(Cli, CutsAndSegmentAndRun) {
  const std::string dir = test::temp_dir("cli-run");
  const std::string mesh = creature_file(dir);
  auto r = run_cli("cuts '" + mesh + "' -n 60 --top 4 -o '" + dir + "/cuts.json'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json cuts = Json::parse(read_file(dir + "/cuts.json"));
  EXPECT_EQ(cuts["cuts"].size(), 4u);
  EXPECT_GE(cuts["cuts"][0]["consistency"].get<double>(), cuts["cuts"][3]["consistency"].get<double>());
  r = run_cli("segment '" + mesh + "' -k 5 -n 60 -o '" + dir + "/s.seg' --ply '" + dir + "/s.ply' --meta '" + dir +
              "/s.json'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_lines(read_file(dir + "/s.seg")), make_voxel_creature(2).mesh.num_faces());
  EXPECT_EQ(Json::parse(read_file(dir + "/s.json"))["segmentation"]["segments"], 5);
  r = run_cli("run '" + mesh + "' -n 60 --out '" + dir + "/out'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"partition.csv", "partition.ply", "cuts.json", "segmentation.seg", "segmentation.ply",
                        "run.json", "convergence.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/out/" + f)) << f;
    EXPECT_NE(r.out.find(dir + "/out/" + f), std::string::npos) << "run does not print where " << f << " is";
  }
  r = run_cli("compare '" + mesh + "' '" + dir + "/s.seg' '" + dir + "/out/segmentation.seg'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Json::parse(r.out).contains("rand_index"));
}

// The JSON a viewer page embeds.
Json page_data(const std::string& page_path) {
  const std::string page = read_file(page_path);
  const std::string open = "<script id=\"randcuts-data\" type=\"application/json\">";
  const size_t at = page.find(open);
  if (at == std::string::npos) return Json();
  const size_t end = page.find("</script>", at);
  return Json::parse(page.substr(at + open.size(), end - at - open.size()));
}

bool viewer_built() { return !viewer_template_path().empty(); }

TEST(Cli, ProgressOnStderrUnlessQuietAndResultsUnchanged) {
  const std::string dir = test::temp_dir("cli-progress");
  const std::string mesh = creature_file(dir);
  ::setenv("RANDCUTS_PROGRESS_INTERVAL", "0", 1);  // a line per update when stderr is a file
  auto r = run_cli("partition '" + mesh + "' -n 50 -o '" + dir + "/a.csv'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("partition: 50/50 samples"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("samples/s"), std::string::npos);
  EXPECT_NE(r.err.find("partition: 1/50 samples"), std::string::npos) << "periodic lines, not only the last";
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no carriage returns in a log file";
  r = run_cli("partition '" + mesh + "' -n 50 --quiet --threads 1 -o '" + dir + "/b.csv'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("samples/s"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(dir + "/a.csv"), read_file(dir + "/b.csv")) << "progress must not change results";
  r = run_cli("segment '" + mesh + "' -k 4 -n 30 -o '" + dir + "/s.seg'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("segment: 4/4 segments"), std::string::npos) << r.err;
  r = run_cli("segment '" + mesh + "' -k 4 -n 30 -q -o '" + dir + "/q.seg'");
  EXPECT_EQ(r.err.find("segments,"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(dir + "/s.seg"), read_file(dir + "/q.seg"));
  r = run_cli("run '" + mesh + "' -k 3 -n 30 --no-view --out '" + dir + "/run'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("run: partition function: 30/30 samples"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("run: segmentation: 3/3 segments"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/run/view.html")) << "--no-view";
  ::unsetenv("RANDCUTS_PROGRESS_INTERVAL");
  // On a terminal: one line rewritten with "\r" (script(1) gives the command a pseudo-terminal).
  if (std::system("command -v script >/dev/null 2>&1") == 0) {
    const std::string binary = test::cli_binary();
    const std::string cmd = "script -qec \"'" + binary + "' partition '" + mesh + "' -n 3000 -o '" + dir +
                            "/t.csv'\" /dev/null > '" + dir + "/tty.txt' 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const std::string tty = read_file(dir + "/tty.txt");
    EXPECT_NE(tty.find("\rpartition: "), std::string::npos) << tty.substr(0, 300);
    EXPECT_NE(tty.find("3,000/3,000 samples"), std::string::npos);
  }
}

TEST(Cli, ViewPagesOfEveryResultFolder) {
  if (!viewer_built()) GTEST_SKIP() << "the viewer page was not built (no Node.js / npm ci)";
  const std::string dir = test::temp_dir("cli-view");
  const std::string mesh = creature_file(dir);
  // run writes view.html with the partition function, cuts and segmentation.
  auto r = run_cli("run '" + mesh + "' -k 4 -n 40 -q --out '" + dir + "/run'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("viewer page: " + dir + "/run/view.html"), std::string::npos);
  Json d = page_data(dir + "/run/view.html");
  ASSERT_TRUE(d.is_object());
  EXPECT_EQ(d["format"], "randcuts-view");
  EXPECT_EQ(d["mesh"]["faces"], make_voxel_creature(2).mesh.num_faces());
  EXPECT_EQ(d["mesh"]["indices"]["length"].get<int>(), 3 * make_voxel_creature(2).mesh.num_faces());
  ASSERT_EQ(d["panels"].size(), 1u);
  const Json& p = d["panels"][0];
  EXPECT_EQ(p["cuts"].size(), 10u);
  EXPECT_EQ(p["cuts"][0]["rank"], 1);
  EXPECT_TRUE(p["cuts"][0].contains("consistency") && p["cuts"][0].contains("multiplicity") && p["cuts"][0].contains("length"));
  EXPECT_EQ(p["segmentation"]["segments"], 4);
  EXPECT_GT(p["partition"]["nonzero_edges"].get<int>(), 0);
  EXPECT_EQ(p["meta"]["run.json"]["command"], "run");
  // partition output without metadata: the mesh must be named.
  r = run_cli("partition '" + mesh + "' -n 20 -q -o '" + dir + "/pf/pf.csv'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli("view '" + dir + "/pf'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "randcuts: error: " + dir + "/pf: no metadata names the mesh (run.json, cuts.json or --meta); give it with --mesh\n");
  r = run_cli("view '" + dir + "/pf' --mesh '" + mesh + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(page_data(dir + "/pf/view.html")["panels"][0]["partition"].is_null());
  // cuts output beside a segment output: side by side, plus another segmentation with metrics.
  ASSERT_EQ(run_cli("cuts '" + mesh + "' -n 30 -q -o '" + dir + "/c/cuts.json'").exit_code, 0);
  ASSERT_EQ(run_cli("segment '" + mesh + "' -k 3 -n 30 -q -o '" + dir + "/s/s.seg' --meta '" + dir + "/s/meta.json'").exit_code, 0);
  r = run_cli("view '" + dir + "/run' --compare '" + dir + "/s' --seg '" + dir + "/s/s.seg' -o '" + dir + "/both.html'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  d = page_data(dir + "/both.html");
  ASSERT_EQ(d["panels"].size(), 3u);
  EXPECT_EQ(d["panels"][1]["segmentation"]["segments"], 3);
  EXPECT_TRUE(d["panels"][2]["metrics_vs_first"]["values"].contains("rand_index"));
  r = run_cli("view '" + dir + "/c'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(page_data(dir + "/c/view.html")["panels"][0]["cuts"].size(), 10u);
  // Bad input: one line naming the file.
  write_file_atomic(dir + "/bad/s.seg", "0\n1\n");
  r = run_cli("view '" + dir + "/bad' --mesh '" + mesh + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1);
  EXPECT_NE(r.err.find(dir + "/bad/s.seg"), std::string::npos) << r.err;
  r = run_cli("view '" + dir + "/nothing-here'");
  EXPECT_EQ(r.err, "randcuts: error: " + dir + "/nothing-here: no such file or folder\n");
}

// A typed array of a viewer page ({"dtype", "length", "base64"}, little-endian).
template <typename T>
std::vector<T> page_array(const Json& a) {
  static const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> bytes;
  uint32_t acc = 0;
  int bits = 0;
  for (char c : a["base64"].get<std::string>()) {
    if (c == '=') break;
    acc = (acc << 6) | static_cast<uint32_t>(alphabet.find(c));
    bits += 6;
    if (bits >= 8) bits -= 8, bytes.push_back(static_cast<unsigned char>((acc >> bits) & 0xff));
  }
  std::vector<T> out(a["length"].get<size_t>());
  EXPECT_EQ(bytes.size(), out.size() * sizeof(T));
  std::memcpy(out.data(), bytes.data(), std::min(bytes.size(), out.size() * sizeof(T)));
  return out;
}

TEST(Cli, ViewOfALargeMeshDrawsADecimationWithTheResultsCarriedOver) {
  if (!viewer_built()) GTEST_SKIP() << "the viewer page was not built (no Node.js / npm ci)";
  const std::string dir = test::temp_dir("cli-view-display");
  const std::string mesh = test::source_path("datasets/meshes/elephant.off");
  const TriangleMesh input = read_mesh(mesh);
  auto r = run_cli("run '" + mesh + "' -k 5 -n 60 -q --display-faces 1500 --out '" + dir + "/run'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json d = page_data(dir + "/run/view.html");
  ASSERT_TRUE(d["mesh"]["display"].is_object());
  const int faces = d["mesh"]["faces"].get<int>();
  EXPECT_LE(faces, 1500);
  EXPECT_GT(faces, 1000);
  EXPECT_EQ(d["mesh"]["display"]["input_faces"].get<int>(), input.num_faces());
  EXPECT_GT(d["mesh"]["display"]["carried_length_share"].get<double>(), 0.999) << "every input edge is drawn somewhere";
  const std::vector<float> positions = page_array<float>(d["mesh"]["positions"]);
  const std::vector<uint32_t> indices = page_array<uint32_t>(d["mesh"]["indices"]);
  ASSERT_EQ(indices.size(), 3u * faces);
  const uint32_t vertices = static_cast<uint32_t>(positions.size() / 3);
  EXPECT_TRUE(std::all_of(indices.begin(), indices.end(), [&](uint32_t v) { return v < vertices; }));
  const Json& p = d["panels"][0];
  // The partition function: on display edges, its largest value kept.
  const std::vector<uint32_t> pf_edges = page_array<uint32_t>(p["partition"]["edges"]);
  EXPECT_TRUE(std::all_of(pf_edges.begin(), pf_edges.end(), [&](uint32_t v) { return v < vertices; }));
  const DualGraph graph = build_dual_graph(input);
  const std::vector<double> pf = read_partition_csv(dir + "/run/partition.csv", graph);
  EXPECT_DOUBLE_EQ(p["partition"]["max"].get<double>(), *std::max_element(pf.begin(), pf.end()));
  EXPECT_LT(p["partition"]["nonzero_edges"].get<int>(), std::count_if(pf.begin(), pf.end(), [](double v) { return v > 0; }));
  // Cuts: display edges, none lost.
  ASSERT_EQ(p["cuts"].size(), 10u);
  for (const Json& c : p["cuts"]) {
    const std::vector<uint32_t> e = page_array<uint32_t>(c["edges"]);
    EXPECT_GT(e.size(), 0u);
    EXPECT_TRUE(std::all_of(e.begin(), e.end(), [&](uint32_t v) { return v < vertices; }));
  }
  // The segmentation: one label per display face, the same segments, and the
  // input's labels again on (almost) all of the area when each input face
  // reads the label of the display face closest to its centroid.
  const std::vector<int32_t> shown = page_array<int32_t>(p["segmentation"]["labels"]);
  ASSERT_EQ(shown.size(), static_cast<size_t>(faces));
  EXPECT_EQ(std::set<int32_t>(shown.begin(), shown.end()).size(), 5u);
  const std::vector<int> labels = read_seg(dir + "/run/segmentation.seg", input.num_faces());
  std::vector<Vec3> centroids(faces);
  for (int f = 0; f < faces; ++f) {
    Vec3 c = Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = indices[3 * f + k];
      c += Vec3(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]) / 3.0;
    }
    centroids[f] = c;
  }
  double agree = 0, total = 0;
  for (int f = 0; f < input.num_faces(); ++f) {
    const Vec3 c = face_centroid(input, f);
    int best = 0;
    for (int g = 1; g < faces; ++g) {
      if ((centroids[g] - c).squaredNorm() < (centroids[best] - c).squaredNorm()) best = g;
    }
    const double area = face_area(input, f);
    total += area;
    if (shown[best] == labels[f]) agree += area;
  }
  EXPECT_GT(agree / total, 0.95);
  // --display-faces 0: the full mesh; a mesh below the limit is drawn as it is.
  ASSERT_EQ(run_cli("view '" + dir + "/run' --display-faces 0 -o '" + dir + "/full.html'").exit_code, 0);
  EXPECT_TRUE(page_data(dir + "/full.html")["mesh"]["display"].is_null());
  EXPECT_EQ(page_data(dir + "/full.html")["mesh"]["faces"].get<int>(), input.num_faces());
  ASSERT_EQ(run_cli("view '" + dir + "/run' -o '" + dir + "/default.html'").exit_code, 0);
  EXPECT_TRUE(page_data(dir + "/default.html")["mesh"]["display"].is_null()) << "5,558 faces < 200,000";
  r = run_cli("view '" + dir + "/run' --display-faces 3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--display-faces: must be 0 or at least 4"), std::string::npos) << r.err;
}

TEST(Cli, InterruptSavesFinishedSamples) {
  const std::string dir = test::temp_dir("cli-interrupt");
  const std::string mesh = creature_file(dir, 4);
  const std::string binary = test::cli_binary();
  const std::string csv = dir + "/pf.csv", json = dir + "/run.json";
  // The signal goes out once the command's own progress says samples are
  // done (a line per sample on the pipe), not after a guessed delay, so a
  // loaded machine cannot make it arrive before the first sample.
  int err_pipe[2];
  ASSERT_EQ(pipe(err_pipe), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    close(err_pipe[0]);
    dup2(err_pipe[1], STDERR_FILENO);
    freopen("/dev/null", "w", stdout);
    setenv("RANDCUTS_PROGRESS_INTERVAL", "0", 1);
    execl(binary.c_str(), binary.c_str(), "partition", mesh.c_str(), "-n", "100000000", "-o", csv.c_str(), "--meta",
          json.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(err_pipe[1]);
  FILE* err = fdopen(err_pipe[0], "r");
  ASSERT_NE(err, nullptr);
  bool signalled = false;
  char line[4096];
  while (std::fgets(line, sizeof line, err)) {  // read to the end so the child never blocks on a full pipe
    if (!signalled && std::strstr(line, "partition: ") && std::strstr(line, "samples/s")) {
      kill(pid, SIGINT);
      signalled = true;
    }
  }
  std::fclose(err);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(signalled) << "no progress line before the command ended";
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const Json j = Json::parse(read_file(json));
  EXPECT_TRUE(j["sampling"]["interrupted"].get<bool>());
  const int done = j["sampling"]["samples_completed"];
  EXPECT_GT(done, 0);
  EXPECT_LT(done, 100000000);
  EXPECT_EQ(read_file(csv).rfind("v0,v1,value\n", 0), 0u);
}

}  // namespace
}  // namespace randcuts
