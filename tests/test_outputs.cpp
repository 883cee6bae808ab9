// File formats shared by all commands, and provenance helpers.
#include "algorithms/outputs.h"

#include "algorithms/errors.h"
#include "algorithms/options.h"
#include "datasets/psb.h"
#include "datasets/synthetic_shapes.h"
#include "algorithms/provenance.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace randcuts {
namespace {

TEST(Outputs, PartitionCsvHasOneSortedRowPerInteriorEdge) {
  const TriangleMesh mesh = make_cube(2);
  const DualGraph g = build_dual_graph(mesh);
  std::vector<double> values(g.num_arcs());
  for (int a = 0; a < g.num_arcs(); ++a) values[a] = a / double(g.num_arcs());
  const std::string csv = partition_csv(g, values);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "v0,v1,value");
  int rows = 0, prev0 = -1, prev1 = -1;
  while (std::getline(in, line)) {
    int v0, v1;
    double v;
    char c1, c2;
    std::istringstream row(line);
    row >> v0 >> c1 >> v1 >> c2 >> v;
    EXPECT_LT(v0, v1);
    EXPECT_TRUE(v0 > prev0 || (v0 == prev0 && v1 > prev1));
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
    prev0 = v0;
    prev1 = v1;
    ++rows;
  }
  EXPECT_EQ(rows, g.num_arcs());
  const std::string path = test::temp_dir("outputs") + "/pf.csv";
  write_partition_csv(path, g, values);
  EXPECT_EQ(read_partition_csv(path, g), values);  // shortest round-trip decimals read back exactly
}

TEST(Outputs, PartitionCsvReaderRejectsForeignEdges) {
  const DualGraph g = build_dual_graph(make_cube(1));
  const std::string dir = test::temp_dir("outputs-bad");
  std::ofstream(dir + "/a.csv") << "v0,v1,value\n0,100000,0.5\n";
  EXPECT_THROW(read_partition_csv(dir + "/a.csv", g), FormatError);
  std::ofstream(dir + "/b.csv") << "a,b,c\n";
  EXPECT_THROW(read_partition_csv(dir + "/b.csv", g), FormatError);
  std::ofstream(dir + "/c.csv") << "v0,v1,value\n0,1,zero\n";
  EXPECT_THROW(read_partition_csv(dir + "/c.csv", g), FormatError);
}

TEST(Outputs, SegFilesRoundTripAndValidate) {
  const std::string dir = test::temp_dir("seg");
  write_seg(dir + "/a.seg", {0, 1, 1, 2});
  EXPECT_EQ(read_seg(dir + "/a.seg", 4), (std::vector<int>{0, 1, 1, 2}));
  EXPECT_THROW(read_seg(dir + "/a.seg", 5), FormatError);
  std::ofstream(dir + "/b.seg") << "0\n-1\n";
  EXPECT_THROW(read_seg(dir + "/b.seg"), FormatError);
}

TEST(Outputs, Sha256MatchesTheStandardVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Outputs, ProvenanceNamesRevisionAndCommandLine) {
  const Json j = provenance_json({"randcuts", "partition", "x.off"});
  EXPECT_EQ(j["tool"], "randcuts");
  EXPECT_FALSE(j["git_revision"].get<std::string>().empty());
  EXPECT_EQ(j["command_line"].size(), 3u);
  EXPECT_EQ(j["started_utc"].get<std::string>().size(), 20u);
}

TEST(Outputs, FormatDoubleRoundTrips) {
  for (double x : {0.0, 0.1, 1.0 / 3.0, 1e-300, 123456.789}) EXPECT_EQ(std::stod(format_double(x)), x);
  EXPECT_EQ(format_double(0.05), "0.05");
}

TEST(Outputs, CutsJsonListsEdgesAsVertexPairs) {
  const DualGraph g = build_dual_graph(make_cube(1));
  ConsistentCut c;
  c.arcs = {0, 3};
  c.consistency = 0.5;
  c.multiplicity = 2;
  const Json j = cuts_json(g, {c});
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["rank"], 1);
  EXPECT_EQ(j[0]["edges"][1][0], g.arc_vertices[3][0]);
  EXPECT_EQ(j[0]["edges"][1][1], g.arc_vertices[3][1]);
}

TEST(Outputs, ColoursAreGreyToBlackAndDistinctPerSegment) {
  const TriangleMesh mesh = make_cube(1);
  const DualGraph g = build_dual_graph(mesh);
  std::vector<double> v(g.num_arcs(), 0.0);
  v[0] = 1.0;
  const VertexColors c = partition_vertex_colors(mesh, g, v);
  EXPECT_EQ(c[g.arc_vertices[0][0]][0], 0);
  int grey = 0;
  for (const auto& x : c) grey += x[0] == 220;
  EXPECT_GT(grey, 0);
  const FaceColors f = segmentation_face_colors({0, 1, 2, 0});
  EXPECT_EQ(f[0], f[3]);
  EXPECT_NE(f[0], f[1]);
  EXPECT_NE(f[1], f[2]);
}

}  // namespace
}  // namespace randcuts
