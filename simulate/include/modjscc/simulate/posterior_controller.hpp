#pragma once
/// \file
/// A controller that decodes with an exact posterior: E[X | B = b, Y = y] for prior N(mu, v), SI
/// noise P_Z, the encoder's normalization P_enc and the channel SNR. The modulo and the
/// piecewise-affine codes' controllers are this with their own posterior.

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/quadrature/posterior.hpp"

namespace modjscc::simulate {

template <class Posterior>
class PosteriorController {
 public:
  /// E[X | B = b, Y = y] (see the posterior's moments() for the errors it throws).
  double decode(double b, double y, double prior_mean, double prior_variance, double pz,
                double p_enc) const {
    return moments(b, y, prior_mean, prior_variance, pz, p_enc).mean;
  }
  /// The full posterior summary at (b, y).
  quadrature::PosteriorMoments moments(double b, double y, double prior_mean, double prior_variance,
                                       double pz, double p_enc) const {
    return posterior_.moments({prior_mean, prior_variance, pz, p_enc, snr_}, b, y);
  }
  /// The encoder it decodes.
  decltype(auto) encoder() const noexcept { return posterior_.encoder(); }
  double snr() const noexcept { return snr_; }  ///< channel SNR (linear)

 protected:
  /// Throws invalid_parameter unless snr > 0.
  PosteriorController(Posterior posterior, double snr)
      : posterior_(std::move(posterior)), snr_(require_positive("snr", snr)) {}

 private:
  Posterior posterior_;
  double snr_;
};

}  // namespace modjscc::simulate
