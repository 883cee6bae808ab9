#include "harness/cli.h"

#include "algorithms/errors.h"
#include "algorithms/parallel.h"
#include "harness/cli_state.h"
#include "harness/provenance.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <new>

namespace randcuts {

namespace {
std::vector<std::string> g_command_line;
}  // namespace

int& command_exit_code() {
  static int code = 0;
  return code;
}

const std::vector<std::string>& command_line() { return g_command_line; }

int run_cli(int argc, char** argv) {
  g_command_line.assign(argv, argv + argc);
  CLI::App app{"randcuts: randomized cuts for 3D mesh analysis (Golovinskiy & Funkhouser 2008)", "randcuts"};
  app.set_version_flag("--version", version_string() + " (" + git_revision() + ")");
  app.require_subcommand(1);
  app.fallthrough(false);
  add_info_command(app);
  add_list_command(app);
  add_graph_command(app);
  add_partition_commands(app);
  add_segment_command(app);
  add_run_command(app);
  add_compare_command(app);
  add_field_command(app);
  add_transform_command(app);
  add_eval_command(app);
  add_experiment_command(app);
  install_interrupt_handler();
  command_exit_code() = 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const InterruptedError& e) {
    std::cerr << "randcuts: interrupted: " << e.what() << "\n";
    return 130;
  } catch (const Error& e) {
    std::cerr << "randcuts: error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "randcuts: error: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "randcuts: internal error: " << e.what() << "\n";
    return 4;
  }
  return command_exit_code();
}

}  // namespace randcuts
