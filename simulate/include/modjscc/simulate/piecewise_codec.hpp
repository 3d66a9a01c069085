#pragma once
/// \file
/// The per-sample code of a general piecewise-affine encoder (the ceiling's map, or any other):
/// the sensor sends f(x / sqrt(P_enc)) and the controller computes the exact posterior mean
/// E[X | B, Y] of quadrature::PiecewisePosterior for prior N(mu, v), SI noise P_Z and that
/// normalization, as the modulo code does (modulo_codec.hpp). Neither call allocates once a
/// thread has decoded a map of as many pieces.

#include "modjscc/core/piecewise_affine.hpp"
#include "modjscc/quadrature/piecewise_posterior.hpp"
#include "modjscc/simulate/posterior_controller.hpp"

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
class PiecewiseController : public PosteriorController<quadrature::PiecewisePosterior> {
 public:
  /// Throws invalid_parameter unless snr > 0.
  PiecewiseController(PiecewiseAffineEncoder encoder, double snr)
      : PosteriorController(quadrature::PiecewisePosterior(std::move(encoder)), snr) {}
};

}  // namespace modjscc::simulate
