#pragma once
/// \file
/// Distortion and SDR of the modulo encoder with the exact MMSE decoder E[X | B, Y], by
/// deterministic adaptive quadrature with an error bound.

#include <string>

#include "modjscc/core/encoder.hpp"
#include "modjscc/core/setting.hpp"

namespace modjscc::quadrature {

/// How the SDR engine integrates. Separated from the problem, as in Ceres' options.
struct SdrOptions {
  /// Requested relative accuracy of the distortion (and so of the SDR), in [1e-13, 1): below,
  /// roundoff in the sums keeps the estimate near 2e-14 whatever the effort.
  double relative_tolerance = 1e-9;
  /// Refinement budget of the outer integral, in panels of 21 nodes.
  int max_panels = 20000;
  /// Evaluate outer panels with OpenMP threads (results do not depend on the thread count).
  bool parallel = true;
};

enum class SdrStatus {
  converged,          ///< error_estimate meets the requested tolerance
  max_panels,         ///< the refinement budget ran out; the value is the best available
  tolerance_not_met,  ///< the integrals converged, but roundoff keeps the estimate above it
};

/// "converged", "max_panels" or "tolerance_not_met".
std::string to_string(SdrStatus status);

/// Result with status, as in Ceres' Solver::Summary.
struct SdrResult {
  double sdr = 0;                      ///< P_X / D
  double distortion = 0;               ///< D = E[(X - E[X|B,Y])^2], in units of P_X
  double error_estimate = 0;           ///< bound on |sdr - exact SDR| (linear units)
  double relative_error_estimate = 0;  ///< error_estimate / sdr
  long evaluations = 0;                ///< outer integrand evaluations
  int panels = 0;                      ///< outer panels at the end
  SdrStatus status = SdrStatus::converged;
};

/// SDR of `encoder` (applied to X / sqrt(P_X)) in `setting`, with the MMSE decoder.
/// Throws invalid_parameter for bad options and outside_supported_range when the partition
/// would need more cells than the engine handles (delta far below the noise scales).
SdrResult sdr_modulo(const ModuloEncoder& encoder, const Setting& setting,
                     const SdrOptions& options = {});

}  // namespace modjscc::quadrature
