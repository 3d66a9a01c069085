#pragma once
// `modjscc example`: the built-in default job (what `modjscc` alone runs).

#include <CLI/CLI.hpp>

namespace modjscc::cli {
/// Prints the built-in example: the paper's Fig. 2 setting (rho_c = 0.9, SNR 10 dB), the SDR of
/// the shipped encoders with the MMSE decoder against the linear, two-sided and no-SI schemes.
void run_example();
/// Registers the `example` subcommand.
void add_example_command(CLI::App& app);
}  // namespace modjscc::cli
