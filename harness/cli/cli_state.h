// Process-wide state of the command line tool shared by the subcommands.
#pragma once

namespace randcuts {
// Exit code a subcommand sets for run_cli to return (0 unless changed).
int& command_exit_code();
// When set, eval and experiment check their arguments and return without
// running (`randcuts submit` validates the command it submits this way).
bool& check_arguments_only();
}  // namespace randcuts
