#pragma once
// `modjscc ceiling`: a locally optimal scalar encoder at one setting, against the modulo optima.

#include <CLI/CLI.hpp>

namespace modjscc::cli {

/// Registers the `ceiling` subcommand on `app`.
void add_ceiling_command(CLI::App& app);

}  // namespace modjscc::cli
