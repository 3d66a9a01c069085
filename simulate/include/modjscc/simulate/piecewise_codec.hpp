#pragma once
/// \file
/// The per-sample code of a general piecewise-affine encoder (the ceiling's map, or any other):
/// the sensor sends f(x / sqrt(P_enc)) and the controller computes the exact posterior mean
/// E[X | B, Y] of quadrature::PiecewisePosterior for prior N(mu, v), SI noise P_Z and that
/// normalization, as the modulo code does (modulo_codec.hpp). Neither call allocates once a
/// thread has decoded a map of as many pieces.

#include "modjscc/core/piecewise_affine.hpp"
#include "modjscc/quadrature/piecewise_posterior.hpp"

namespace modjscc::simulate {

/// The sensor of a piecewise-affine code.
class PiecewiseSensor {
 public:
  explicit PiecewiseSensor(PiecewiseAffineEncoder encoder) : encoder_(std::move(encoder)) {}
  /// A = f(x / sqrt(P_enc)); throws invalid_parameter unless x is finite and P_enc > 0.
  double encode(double x, double p_enc) const;
  /// The map it applies.
  const PiecewiseAffineEncoder& encoder() const noexcept { return encoder_; }

 private:
  PiecewiseAffineEncoder encoder_;
};

/// The controller of a piecewise-affine code for channel SNR `snr` (linear).
class PiecewiseController {
 public:
  /// Throws invalid_parameter unless snr > 0.
  PiecewiseController(PiecewiseAffineEncoder encoder, double snr);
  /// E[X | B = b, Y = y] (see quadrature::PiecewisePosterior::moments for the errors it throws).
  double decode(double b, double y, double prior_mean, double prior_variance, double pz,
                double p_enc) const {
    return moments(b, y, prior_mean, prior_variance, pz, p_enc).mean;
  }
  /// The full posterior summary at (b, y).
  quadrature::PosteriorMoments moments(double b, double y, double prior_mean, double prior_variance,
                                       double pz, double p_enc) const {
    return posterior_.moments({prior_mean, prior_variance, pz, p_enc, snr_}, b, y);
  }
  /// The map it decodes.
  const PiecewiseAffineEncoder& encoder() const noexcept { return posterior_.encoder(); }
  double snr() const noexcept { return snr_; }  ///< channel SNR (linear)

 private:
  quadrature::PiecewisePosterior posterior_;
  double snr_;
};

}  // namespace modjscc::simulate
