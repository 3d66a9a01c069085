#pragma once
// `modjscc optimize`: the power-constrained optimum (alpha, beta, Delta) at one setting.

#include <CLI/CLI.hpp>

#include "modjscc/optimize/encoder_search.hpp"
#include "output.hpp"

namespace modjscc::cli {

/// The fields every optimum record shares: representative, alpha, beta, delta, power, sdr,
/// sdr_db.
Record optimum_fields(const optimize::EncoderSearchResult& result);

/// The record of `modjscc optimize --json`: snr_db, px, pz, representative, alpha, beta, delta,
/// power, sdr, sdr_db, sdr_linear, sdr_two_sided, evaluations, status.
Record optimize_record(const Setting& setting, const optimize::EncoderSearchResult& result);

/// Registers the `optimize` subcommand on `app`.
void add_optimize_command(CLI::App& app);

}  // namespace modjscc::cli
