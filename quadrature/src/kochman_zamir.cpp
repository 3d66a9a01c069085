#include "modjscc/quadrature/kochman_zamir.hpp"

#include <cmath>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/normal.hpp"

namespace modjscc::quadrature {

ModuloEncoder kochman_zamir_encoder(double delta, double gamma) {
  require_positive("delta", delta);
  require_positive("gamma", gamma);
  return ModuloEncoder(0.0, gamma, 2.0 * delta / gamma);
}

double sdr_kochman_zamir_linear_decoder(double delta, double gamma, const Setting& setting) {
  require_positive("delta", delta);
  require_positive("gamma", gamma);
  const double s2 = setting.si_noise_ratio(), sigma2 = 1.0 / setting.snr();
  // Unfolded statistics: Yn = Xn + Zn, U = N - gamma Zn; Xn is uncorrelated with U.
  const double var_y = 1.0 + s2, var_u = sigma2 + gamma * gamma * s2, cov_yu = -gamma * s2;
  const double det = var_y * var_u - cov_yu * cov_yu;
  const double a = var_u / det, b = -cov_yu / det;  // (a, b) = Sigma^{-1} (Cov(Xn,Yn), 0)
  // Moments of the folded [U]_L, L = 2 delta, over the cells k L +- L/2 (out to 40 sd). Once U
  // spreads over many periods, [U] is uniform and E[[U]^2] = E[U [U]] = L^2/12 up to terms of
  // order exp(-2 pi^2 sd^2 / L^2) (Poisson summation): below 1e-500 beyond 8 periods per sd,
  // where summing the cells would cost sd/L terms (1e16 at SNR -300 dB).
  const double period = 2.0 * delta, sd = std::sqrt(var_u);
  double folded_square = period * period / 12, folded_times_u = folded_square;
  const long reach = sd > 8 * period ? -1 : static_cast<long>(std::ceil(40.0 * sd / period)) + 1;
  if (reach >= 0) folded_square = folded_times_u = 0;
  for (long k = -reach; k <= reach; ++k) {
    const double centre = static_cast<double>(k) * period;
    const auto t =
        normal::truncated_moments((centre - 0.5 * period) / sd, (centre + 0.5 * period) / sd);
    const double mass = std::exp(t.log_mass), mean = sd * t.mean, variance = var_u * t.variance;
    folded_square += mass * (variance + (mean - centre) * (mean - centre));
    folded_times_u += mass * (variance + mean * (mean - centre));
  }
  // E[Zn [U]] = E[E[Zn | U] [U]] = (Cov(Zn, U)/Var U) E[U [U]].
  const double z_times_folded = (-gamma * s2 / var_u) * folded_times_u;
  const double distortion =
      (1 - a) * (1 - a) + a * a * s2 + 2 * a * b * z_times_folded + b * b * folded_square;
  return 1.0 / distortion;
}

}  // namespace modjscc::quadrature
