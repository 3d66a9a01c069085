#pragma once
// `modjscc sdr`: the SDR of one modulo encoder (or a CSV batch of them) with the MMSE decoder.

#include <CLI/CLI.hpp>

#include "modjscc/core/encoder.hpp"
#include "modjscc/core/setting.hpp"
#include "output.hpp"

namespace modjscc::cli {

/// One point to evaluate: a setting and an encoder on the normalized source.
struct SdrPoint {
  Setting setting;
  ModuloEncoder encoder;
  bool normalize = false;  ///< rescale (alpha, beta) to unit power before evaluating
};

/// The record of `modjscc sdr --json`: snr_db, px, pz, representative, alpha, beta, delta,
/// power, admissible, sdr, sdr_db, distortion, error_estimate, sdr_linear, sdr_two_sided,
/// sdr_no_si.
Record sdr_record(const SdrPoint& point, double relative_tolerance);

/// Registers the `sdr` subcommand on `app`.
void add_sdr_command(CLI::App& app);

}  // namespace modjscc::cli
