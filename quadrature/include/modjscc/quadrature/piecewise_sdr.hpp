#pragma once
/// \file
/// Distortion and SDR of a piecewise-affine encoder with the exact MMSE decoder E[X | B, Y], by
/// nested adaptive quadrature with an error estimate.

#include "modjscc/core/piecewise_affine.hpp"
#include "modjscc/core/setting.hpp"
#include "modjscc/quadrature/sdr.hpp"

namespace modjscc::quadrature {

/// SDR of `encoder` (applied to X / sqrt(P_X)) in `setting`, with the MMSE decoder:
/// D = integral dy integral db p(b, y) Var[X | b, y], the posterior's variance exact (a mixture
/// of truncated Gaussians, one per piece) and both integrals globally adaptive G10/K21 with
/// breakpoints where the posterior's pieces switch. Throws invalid_parameter for bad options and
/// outside_supported_range when the work would exceed about ten CPU seconds.
SdrResult sdr_piecewise(const PiecewiseAffineEncoder& encoder, const Setting& setting,
                        const SdrOptions& options = {});

}  // namespace modjscc::quadrature
