#pragma once
// `modjscc simulate`: closed-loop Monte Carlo of Schemes 1-5.

#include <CLI/CLI.hpp>

namespace modjscc::cli {

/// Registers the `simulate` subcommand on `app`.
void add_simulate_command(CLI::App& app);

}  // namespace modjscc::cli
