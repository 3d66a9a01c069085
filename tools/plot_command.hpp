#pragma once
// `modjscc plot sdr` and `modjscc reproduce fig2`: SDR versus SNR for every scheme, drawn
// with gnuplot, with the data beside the picture as CSV.

#include <CLI/CLI.hpp>

namespace modjscc::cli {

/// Registers the `plot` and `reproduce` subcommands on `app`.
void add_plot_commands(CLI::App& app);

}  // namespace modjscc::cli
