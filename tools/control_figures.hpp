#pragma once
// `modjscc reproduce fig3|fig4|fig5`: the paper's control figures by closed-loop Monte Carlo,
// as the authors computed them and as the paper states the schemes.

#include <CLI/CLI.hpp>

namespace modjscc::cli {

/// Registers fig3, fig4 and fig5 on the `reproduce` subcommand.
void add_control_figure_commands(CLI::App& reproduce);

}  // namespace modjscc::cli
