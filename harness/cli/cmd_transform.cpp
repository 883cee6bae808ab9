// `randcuts transform`: the mesh variants of the stability experiments as
// files (quadric decimation, vertex noise), for figures and for users.
#include "algorithms/mesh/decimation.h"
#include "algorithms/framework/errors.h"
#include "algorithms/io/mesh_io.h"
#include "datasets/synthetic_shapes.h"
#include "algorithms/mesh/surface_transfer.h"
#include "datasets/psb.h"
#include "harness/cli/cli.h"
#include "harness/cli/cli_common.h"
#include "harness/cli/stage_progress.h"
#include "harness/experiments/vertex_noise.h"

#include <iostream>
#include <limits>

namespace randcuts {

void add_transform_command(CLI::App& app, Registry& /*registry*/) {
  struct Args {
    std::string mesh, out, labels, labels_out;
    int faces = 0;
    double noise = 0;
    unsigned long long noise_seed = 1;
    bool quiet = false;
    std::string decimator = "openmesh";
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("transform", "decimate a mesh and/or add vertex noise (as the experiments do)");
  cmd->add_option("mesh", a->mesh, "mesh file")->required();
  cmd->add_option("--faces", a->faces, "bring to this many faces: midpoint-subdivide while fewer, then quadric-decimate (0 = keep)");
  cmd->add_option("--noise", a->noise, "move vertices by N(0, sigma x mean edge length) along random directions");
  cmd->add_option("--noise-seed", a->noise_seed, "seed of the noise")->check(unsigned_64_validator())->capture_default_str();
  cmd->add_option("--decimator", a->decimator, "simplifier for --faces: openmesh, meshoptimizer or auto")
      ->capture_default_str();
  cmd->add_option("-o,--output", a->out, "output mesh (.off, .obj, .ply or .stl)")->required();
  cmd->add_option("--labels", a->labels, "a segmentation (.seg) of MESH to carry to the output (closest face)");
  cmd->add_option("--labels-out", a->labels_out, "where --labels goes: one label per output face");
  add_quiet_option(*cmd, a->quiet);
  cmd->callback([a] {
    format_from_extension(a->out);  // a bad output name fails before any work
    const Decimator decimator = parse_decimator(a->decimator);
    if (a->faces < 0 || a->noise < 0) throw InvalidArgumentError("--faces and --noise must not be negative");
    // Subdivision quadruples the faces: stopping below 4 x --faces must stay within int indices.
    constexpr int kMaxFaces = std::numeric_limits<int>::max() / 4;
    if (a->faces > kMaxFaces) throw InvalidArgumentError("--faces must be at most " + with_commas(kMaxFaces));
    if (a->labels.empty() != a->labels_out.empty()) throw InvalidArgumentError("--labels and --labels-out go together");
    StageProgress progress("transform", a->quiet);
    progress.stage("reading " + a->mesh);
    TriangleMesh mesh = read_mesh(a->mesh);
    const TriangleMesh input = a->labels.empty() ? TriangleMesh{} : mesh;
    if (a->faces > 0) {
      while (mesh.num_faces() < a->faces) {  // as the timing ladder does
        progress.stage("subdividing " + with_commas(mesh.num_faces()) + " faces");
        mesh = subdivide_midpoint(mesh);
      }
      progress.stage("decimating " + with_commas(mesh.num_faces()) + " to " + with_commas(a->faces) + " faces");
      DecimationOptions d;
      d.target_faces = a->faces;
      d.decimator = decimator;
      mesh = decimate(mesh, d).mesh;
    }
    if (a->noise > 0) {
      progress.stage("adding noise");
      const DualGraph g = build_dual_graph(mesh);
      mesh = add_vertex_noise(mesh, a->noise, mean_edge_length(g), a->noise_seed);
    }
    progress.stage("writing " + a->out);
    write_mesh(a->out, mesh);
    std::cerr << a->mesh << " -> " << with_commas(mesh.num_faces()) << " faces\n";
    std::vector<std::pair<std::string, std::string>> outputs = {{"mesh", a->out}};
    if (!a->labels.empty()) {
      progress.stage("carrying the labels over");
      write_seg(a->labels_out, transfer_face_labels(input, read_seg(a->labels, input.num_faces()), mesh));
      outputs.emplace_back("segmentation", a->labels_out);
    }
    progress.done();
    print_outputs(outputs);
  });
}

}  // namespace randcuts
