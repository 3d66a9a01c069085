#pragma once
// `modjscc bounds`: the steady-state LQG costs of Schemes 1-3 and the Theorem 1 (achievable) and
// Theorem 2 (impossibility) bounds. With no arguments: the paper's Fig. 3 setup.

#include <CLI/CLI.hpp>

namespace modjscc::cli {

/// Registers the `bounds` subcommand on `app`.
void add_bounds_command(CLI::App& app);

/// Runs `bounds` on the paper's Fig. 3 setup (what `modjscc` alone does).
void run_default_bounds();

}  // namespace modjscc::cli
