#pragma once
// `modjscc plot gap`: the ceiling's gain over the modulo optima, from a `table --rows ceiling`.

#include <CLI/CLI.hpp>

namespace modjscc::cli {

/// Registers `gap` on the `plot` subcommand.
void add_gap_figure_command(CLI::App& plot);

}  // namespace modjscc::cli
