#include "algorithms/mesh_io.h"
#include "harness/cli/cli.h"
#include "harness/cli/cli_common.h"

#include <iostream>

namespace randcuts {

void add_info_command(CLI::App& app, Registry& /*registry*/) {
  struct Args {
    std::vector<std::string> meshes;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("info", "validate meshes and print a one-line summary of each");
  cmd->add_option("mesh", args->meshes, "mesh files (.off, .obj, .ply, .stl)")->required();
  cmd->add_flag("--json", args->json, "print JSON instead of the summary line");
  cmd->callback([args] {
    for (const auto& path : args->meshes) {
      const LoadedMesh m = load_mesh(path, {});
      if (args->json) {
        std::cout << mesh_json(m).dump(2) << "\n";
      } else {
        std::cout << summary_line(path, m.summary) << "\n";
      }
    }
  });
}

}  // namespace randcuts
