#pragma once
// `modjscc simulate`: closed-loop Monte Carlo of Schemes 1-5.

#include <CLI/CLI.hpp>
#include <string>

#include "simulation_parts.hpp"

namespace modjscc::cli {

/// Registers the `simulate` subcommand on `app`.
void add_simulate_command(CLI::App& app);

/// Writes to `out` what `modjscc simulate ARGUMENTS --out out` writes, from the merged parts'
/// complete checkpoint (nothing is simulated). Throws std::invalid_argument when the arguments
/// no longer parse or give another job than the parts' signature.
void write_merged_simulation(const MergedSimulation& merged, const std::string& out);

}  // namespace modjscc::cli
