#pragma once
// The flags that give modulo coefficients (--alpha, --beta, --delta, --normalize), shared by the
// subcommands that otherwise optimize them.

#include <CLI/CLI.hpp>
#include <cmath>
#include <optional>

#include "modjscc/core/encoder.hpp"

namespace modjscc::cli {

struct CoefficientFlags {
  double alpha = NAN, beta = NAN, delta = NAN;
  bool normalize = false;
};

/// Registers --alpha, --beta, --delta and --normalize on `command`.
void add_coefficient_options(CLI::App& command, CoefficientFlags& flags);

/// The given encoder, or nothing when no coefficient was given. Throws std::invalid_argument
/// naming the flag for a partial triple, a bad value, or power E[A^2] > 1 without --normalize.
std::optional<ModuloEncoder> given_encoder(const CoefficientFlags& flags,
                                           Representative representative);

}  // namespace modjscc::cli
