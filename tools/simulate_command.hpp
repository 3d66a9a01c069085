#pragma once
// `modjscc simulate`: closed-loop Monte Carlo of Schemes 1-5, and what the control figures
// share with it.

#include <CLI/CLI.hpp>
#include <string>

#include "modjscc/core/control_cost.hpp"
#include "modjscc/core/encoder.hpp"
#include "modjscc/simulate/closed_loop.hpp"

namespace modjscc::cli {

/// Registers the `simulate` subcommand on `app`.
void add_simulate_command(CLI::App& app);

/// Scheme 3's coefficients optimized jointly with its steady state (as `bounds` does).
ModuloEncoder optimal_encoder(const ControlSetup& setup, const SiModel& si,
                              Representative representative);

/// One line naming the scheme, setup, code, encoder and Monte Carlo size.
std::string describe_simulation(const ControlSetup& setup, const SiModel& si,
                                const simulate::SimulationOptions& options);

}  // namespace modjscc::cli
