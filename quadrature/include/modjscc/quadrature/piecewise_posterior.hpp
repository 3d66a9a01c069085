#pragma once
/// \file
/// The exact MMSE decoder E[X | B, Y] of a piecewise-affine encoder, in the decoder setting of
/// posterior.hpp (prior N(mu, v), SI Y = X + Z, channel B = f(X / sqrt(P_enc)) + N).
///
/// On piece j the encoder is affine with its own slope, so prior x SI x channel is a scaled
/// Gaussian restricted to the piece, with a variance of its own; the posterior is the mixture of
/// these truncated Gaussians over all pieces, weighted in the log domain.

#include "modjscc/core/piecewise_affine.hpp"
#include "modjscc/quadrature/posterior.hpp"

namespace modjscc::quadrature {

class PiecewisePosterior {
 public:
  /// The decoder of `encoder` (applied to X / sqrt(P_enc)).
  explicit PiecewisePosterior(PiecewiseAffineEncoder encoder) : encoder_(std::move(encoder)) {}

  /// Mean, variance and evidence at (b, y), every piece summed (PosteriorMoments::cells counts
  /// those that weigh: within e^-40 of the heaviest). Allocates nothing once a thread has
  /// decoded a map of this many pieces. Throws invalid_parameter for an invalid setting or
  /// non-finite b, y, and outside_supported_range when the moments overflow.
  PosteriorMoments moments(const DecoderSetting& setting, double b, double y) const;

  /// The encoder it decodes.
  const PiecewiseAffineEncoder& encoder() const noexcept { return encoder_; }

 private:
  PiecewiseAffineEncoder encoder_;
};

}  // namespace modjscc::quadrature
