#pragma once
/// \file
/// The modulo code per sample: the sensor sends f(x / sqrt(P_enc)) (Scheme 3: x the controller's
/// prediction error, P_enc = P_{t|t-1}; Schemes 4-5: x the state, P_enc = P_{X_t}), and the
/// controller computes the exact posterior mean E[X | B, Y] of quadrature::ModuloPosterior for
/// prior N(mu, v), SI noise P_Z and that normalization. Neither call allocates.

#include "modjscc/core/encoder.hpp"
#include "modjscc/quadrature/posterior.hpp"

namespace modjscc::simulate {

/// The sensor of the modulo code.
class ModuloSensor {
 public:
  /// The sensor of `encoder`.
  explicit ModuloSensor(const ModuloEncoder& encoder) : encoder_(encoder) {}
  /// A = f(x / sqrt(P_enc)); throws invalid_parameter unless P_enc > 0.
  double encode(double x, double p_enc) const;
  /// The encoder it applies.
  const ModuloEncoder& encoder() const noexcept { return encoder_; }

 private:
  ModuloEncoder encoder_;
};

/// The controller of the modulo code for channel SNR `snr` (linear).
class ModuloController {
 public:
  /// Throws invalid_parameter unless snr > 0.
  ModuloController(const ModuloEncoder& encoder, double snr);
  /// E[X | B = b, Y = y] (see quadrature::ModuloPosterior::moments for the errors it throws).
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
  const ModuloEncoder& encoder() const noexcept { return posterior_.encoder(); }
  double snr() const noexcept { return snr_; }  ///< channel SNR (linear)

 private:
  quadrature::ModuloPosterior posterior_;
  double snr_;
};

}  // namespace modjscc::simulate
