#pragma once
// What both SDR engines share: the check of their options, and the result with status from the
// distortion integral.

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/quadrature/adaptive.hpp"
#include "modjscc/quadrature/sdr.hpp"

namespace modjscc::quadrature::detail {

/// Throws invalid_parameter unless relative_tolerance is in [1e-13, 1) and max_panels >= 1.
inline void validate(const SdrOptions& options) {
  if (!(options.relative_tolerance >= 1e-13 && options.relative_tolerance < 1.0))
    throw invalid_parameter("relative_tolerance", options.relative_tolerance, "[1e-13, 1)");
  if (options.max_panels < 1) throw invalid_parameter("max_panels", options.max_panels, "[1, inf)");
}

/// The SDR from the distortion integral `r` (its error already the reported bound), with the
/// status against the requested relative tolerance.
inline SdrResult sdr_result(const AdaptiveResult& r, double relative_tolerance) {
  SdrResult result;
  result.distortion = r.value;
  result.sdr = 1.0 / r.value;
  result.relative_error_estimate = r.error / r.value;
  result.error_estimate = result.sdr * result.relative_error_estimate;
  result.evaluations = r.evaluations;
  result.panels = r.panels;
  result.status = !r.converged ? SdrStatus::max_panels
                  : result.relative_error_estimate > relative_tolerance
                      ? SdrStatus::tolerance_not_met
                      : SdrStatus::converged;
  return result;
}

}  // namespace modjscc::quadrature::detail
