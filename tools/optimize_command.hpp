#pragma once
// `modjscc optimize`: the power-constrained optimum (alpha, beta, Delta) at one setting.

#include <CLI/CLI.hpp>

namespace modjscc::cli {

/// Registers the `optimize` subcommand on `app`.
void add_optimize_command(CLI::App& app);

}  // namespace modjscc::cli
