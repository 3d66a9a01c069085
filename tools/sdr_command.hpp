#pragma once
// `modjscc sdr`: the SDR of one modulo encoder (or a CSV batch of them) with the MMSE decoder.

#include <CLI/CLI.hpp>

namespace modjscc::cli {

/// Registers the `sdr` subcommand on `app`.
void add_sdr_command(CLI::App& app);

}  // namespace modjscc::cli
