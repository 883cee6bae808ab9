// The `randcuts` command-line tool. Each subcommand lives in its own
// harness/cmd_*.cpp file and registers itself here explicitly.
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace randcuts {

// Runs the tool; returns the process exit code. Errors from the library are
// printed as one line "randcuts: error: <message>" with exit code 2;
// interruption (SIGINT/SIGTERM) exits with 130 after saving finished work.
int run_cli(int argc, char** argv);

// The full command line, for run metadata.
const std::vector<std::string>& command_line();

// Subcommand registration (one per harness/cmd_*.cpp).
void add_info_command(CLI::App& app);
void add_list_command(CLI::App& app);
void add_graph_command(CLI::App& app);
void add_partition_commands(CLI::App& app);  // partition, cuts
void add_segment_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_field_command(CLI::App& app);
void add_transform_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_experiment_command(CLI::App& app);

}  // namespace randcuts
