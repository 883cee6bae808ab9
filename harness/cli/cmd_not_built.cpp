// The core program (RANDCUTS_FULL_PROGRAM=OFF, the quick start's build) has no
// `study`, `experiment`, `register` or `deform`: they need the baselines,
// registration and deformation, half of the compile time. Each is still a
// subcommand, so `randcuts --help` lists it and using it says how to build it
// (one line, exit 2, like every input error).
#include "harness/cli/cli.h"
#include "harness/cli/cli_state.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

namespace randcuts {

namespace {
void add_not_built_command(CLI::App& app, const std::string& name, const std::string& what) {
  auto* cmd = app.add_subcommand(name, what + " (not in this build: the core program; scripts/test.sh builds it)");
  cmd->allow_extras();
  cmd->callback([name] {
    std::cerr << "randcuts: error: `randcuts " << name
              << "` is not in this build: the quick start builds the core program only; "
                 "scripts/test.sh (or cmake -DRANDCUTS_FULL_PROGRAM=ON) builds every command\n";
    command_exit_code() = 2;
  });
}
}  // namespace

void add_study_command(CLI::App& app, Registry&) {
  add_not_built_command(app, "study", "the 2009 benchmark study's algorithms on a data set");
}
void add_experiment_command(CLI::App& app, Registry&) {
  add_not_built_command(app, "experiment", "the paper's section 6 experiments");
}
void add_register_command(CLI::App& app, Registry&) {
  add_not_built_command(app, "register", "register two meshes by their partition functions (section 7.3)");
}
void add_deform_command(CLI::App& app, Registry&) {
  add_not_built_command(app, "deform", "deform a mesh, stiff where cuts are unlikely (section 7.4)");
}

}  // namespace randcuts
