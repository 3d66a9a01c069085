#pragma once
// `modjscc horizon`: finite-horizon expected costs Jbar_T of Schemes 1-3, as CSV and a picture.

#include <CLI/CLI.hpp>

namespace modjscc::cli {

/// Registers the `horizon` subcommand on `app`.
void add_horizon_command(CLI::App& app);

}  // namespace modjscc::cli
