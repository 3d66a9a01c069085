#pragma once
/// \file
/// The modulo code per sample: the sensor sends f(x / sqrt(P_enc)) (Scheme 3: x the controller's
/// prediction error, P_enc = P_{t|t-1}; Schemes 4-5: x the state, P_enc = P_{X_t}), and the
/// controller computes the exact posterior mean E[X | B, Y] of quadrature::ModuloPosterior for
/// prior N(mu, v), SI noise P_Z and that normalization. Neither call allocates.

#include "modjscc/core/encoder.hpp"
#include "modjscc/quadrature/posterior.hpp"
#include "modjscc/simulate/posterior_controller.hpp"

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
class ModuloController : public PosteriorController<quadrature::ModuloPosterior> {
 public:
  /// Throws invalid_parameter unless snr > 0.
  ModuloController(const ModuloEncoder& encoder, double snr)
      : PosteriorController(quadrature::ModuloPosterior(encoder), snr) {}
};

}  // namespace modjscc::simulate
