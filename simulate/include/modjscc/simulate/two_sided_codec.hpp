#pragma once
/// \file
/// Scheme 1 (two-sided SI, the benchmark) per sample: the sensor also sees the SI Y and the
/// controller's prediction, and sends the innovation of X given both at unit power; everything
/// is jointly Gaussian, so the controller's MMSE estimate is linear (paper Sec. IV-A).

namespace modjscc::simulate {

/// The sensor of Scheme 1.
class TwoSidedSensor {
 public:
  /// A_t = (x - mu - rho (y - mu)) / sqrt(P_Z || v), rho = v/(v + P_Z), for prior N(mu, v) of
  /// x and SI y = x + Z, Z ~ N(0, P_Z). Throws invalid_parameter for v or P_Z not positive.
  double encode(double x, double y, double prior_mean, double prior_variance, double pz) const;
};

/// The controller of Scheme 1 for channel SNR `snr` (linear).
class TwoSidedController {
 public:
  /// Throws invalid_parameter unless snr > 0.
  explicit TwoSidedController(double snr);
  /// E[X | B = b, Y = y] = mu + rho (y - mu) + sqrt(P_Z || v) b / (1 + 1/SNR).
  double decode(double b, double y, double prior_mean, double prior_variance, double pz) const;
  /// Its MSE (P_Z || v) / (1 + SNR).
  double filtered_variance(double prior_variance, double pz) const;
  double snr() const noexcept { return snr_; }  ///< channel SNR (linear)

 private:
  double snr_;
};

}  // namespace modjscc::simulate
