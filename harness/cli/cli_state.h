// Exit code a subcommand sets for run_cli to return (0 unless changed).
#pragma once

namespace randcuts {
int& command_exit_code();
}  // namespace randcuts
