#include "modjscc/quadrature/piecewise_posterior.hpp"

#include <cmath>

#include "modjscc/core/invalid_parameter.hpp"
#include "piece_mixture.hpp"

namespace modjscc::quadrature {
namespace {

constexpr double log_2pi = 1.83787706640934548356;

}  // namespace

PosteriorMoments PiecewisePosterior::moments(const DecoderSetting& setting, double b,
                                             double y) const {
  validate(setting);
  require_finite("b", b);
  require_finite("y", y);
  // Prior times SI: N(x; mu_y, v_y), with evidence N(y; mu, v + P_Z).
  const double v = setting.prior_variance, pz = setting.pz;
  const double v_y = v * pz / (v + pz);
  const double mu_y = v_y * (setting.prior_mean / v + y / pz);
  if (!std::isfinite(mu_y) || !std::isfinite(v_y))
    throw outside_supported_range("the posterior's prior-and-SI mean or variance overflows (" +
                                  format_number(mu_y) + ", " + format_number(v_y) +
                                  "): outside supported range");
  // Buffers per thread: after a thread's first call on this many pieces, none allocates.
  thread_local std::vector<detail::PieceComponent> components;
  thread_local std::vector<detail::PieceLine> lines;
  components.clear();
  const detail::PieceObservation seen{mu_y, v_y, std::sqrt(setting.p_enc), 1.0 / setting.snr, b};
  detail::piece_lines(encoder_.pieces(), seen, lines);
  detail::add_piece_components(encoder_.pieces(), lines, 0, encoder_.pieces().size(), seen,
                               components);
  const detail::MixtureMoments mixture = detail::mixture_moments(components);
  if (!std::isfinite(mixture.mean) || !std::isfinite(mixture.variance) ||
      !std::isfinite(mixture.log_mass))
    throw outside_supported_range("the posterior mean or variance is not finite (" +
                                  format_number(mixture.mean) + ", " +
                                  format_number(mixture.variance) + "): outside supported range");
  const double y_deviation = y - setting.prior_mean;
  const double log_evidence_y =
      -0.5 * (y_deviation * y_deviation / (v + pz) + std::log(v + pz) + log_2pi);
  return {mixture.mean, mixture.variance, log_evidence_y - 0.5 * log_2pi + mixture.log_mass,
          static_cast<int>(components.size())};
}

}  // namespace modjscc::quadrature
