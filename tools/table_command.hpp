#pragma once
// `modjscc table`: the optimum encoder over a grid of (SNR, P_X/P_Z), resumable.

#include <CLI/CLI.hpp>

namespace modjscc::cli {

/// Registers the `table` subcommand on `app`.
void add_table_command(CLI::App& app);

}  // namespace modjscc::cli
