#include "modjscc/quadrature/posterior.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "mixture_sum.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/normal.hpp"

namespace modjscc::quadrature {
namespace {

constexpr double log_2pi = 1.83787706640934548356;
constexpr double log_2 = 0.69314718055994530942;
// Cells whose mass is provably below e^-50 of the largest one are not summed.
constexpr double negligible_log_ratio = 50.0;
constexpr long max_cells = 200000;

}  // namespace

void validate(const DecoderSetting& setting) {
  require_finite("prior_mean", setting.prior_mean);
  require_positive("prior_variance", setting.prior_variance);
  require_positive("pz", setting.pz);
  require_positive("p_enc", setting.p_enc);
  require_positive("snr", setting.snr);
}

ModuloPosterior::ModuloPosterior(const ModuloEncoder& encoder) : encoder_(encoder) {
  for (long k = -cached_cells; k <= cached_cells; ++k)
    offsets_[k + cached_cells] = encoder_.offset(k);
}

PosteriorMoments ModuloPosterior::moments(const DecoderSetting& setting, double b, double y) const {
  validate(setting);
  require_finite("b", b);
  require_finite("y", y);
  const double scale = std::sqrt(setting.p_enc);
  const double gain = encoder_.beta() / scale;  // slope of the encoder in x
  const double noise_variance = 1.0 / setting.snr;
  // Prior times SI: N(x; mu_y, v_y), with evidence N(y; mu, v + P_Z).
  const double v = setting.prior_variance, pz = setting.pz;
  const double v_y = v * pz / (v + pz);
  const double mu_y = v_y * (setting.prior_mean / v + y / pz);
  // Times the channel on a cell: b = c_k + gain*x + N, predictive N(b; c_k + gain mu_y, s^2).
  const double predictive_variance = noise_variance + gain * gain * v_y;
  const double v_post = v_y * noise_variance / predictive_variance;
  const double sd_post = std::sqrt(v_post), sd_y = std::sqrt(v_y);
  const double innovation_gain = v_y * gain / predictive_variance;
  // Cell log masses below omit the common -log(2 pi s^2)/2 of the predictive density. An
  // unseen cell's joint mass is at most its prior mass times the channel density's maximum
  // 1/sqrt(2 pi sigma^2): in these units, its prior mass times sqrt(s^2 / sigma^2).
  const double channel_bound = 0.5 * std::log(predictive_variance / noise_variance);
  detail::MixtureSum sum;
  sum.pivot = mu_y;
  int cells = 0;
  auto add_interval = [&](double lower, double upper, double cell_offset) {
    const double residual = b - cell_offset - gain * mu_y;
    const double m = mu_y + innovation_gain * residual;
    const auto t = normal::truncated_moments((lower - m) / sd_post, (upper - m) / sd_post);
    sum.add(-0.5 * residual * residual / predictive_variance + t.log_mass, m + sd_post * t.mean,
            v_post * t.variance);
    ++cells;
  };
  auto add_cell = [&](long k) {
    add_interval(scale * encoder_.cell_lower(k), scale * encoder_.cell_upper(k), offset(k));
  };
  // Walk outwards from the cell holding mu_y; stop in each direction once a cell's prior mass
  // falls e^-50 below the best cell found (further cells have still less). The prior mass of a
  // cell whose near end lies d > 0 standard deviations away is below Q(d) <= exp(-d^2/2)/2.
  if (!std::isfinite(mu_y / scale) || !std::isfinite(predictive_variance))
    throw outside_supported_range("the posterior's prior-and-SI mean or variance overflows (" +
                                  format_number(mu_y) + ", " + format_number(v_y) +
                                  "): outside supported range");
  const long centre = encoder_.cell_index(mu_y / scale);
  // alpha = beta: every offset is zero, the encoder is linear and the mixture one Gaussian.
  const bool linear = encoder_.alpha() == encoder_.beta();
  if (linear)
    add_interval(-normal::infinity, normal::infinity, 0.0);
  else
    add_cell(centre);
  for (int direction : {+1, -1}) {
    if (linear) break;
    for (long k = centre + direction;; k += direction) {
      if (cells > max_cells)
        throw outside_supported_range("posterior needs more than " + std::to_string(max_cells) +
                                      " cells: outside supported range");
      const double near_end =
          scale * (direction > 0 ? encoder_.cell_lower(k) : encoder_.cell_upper(k));
      const double d = std::abs(near_end - mu_y) / sd_y;
      if (-0.5 * d * d - log_2 + channel_bound < sum.log_max - negligible_log_ratio) break;
      add_cell(k);
    }
  }
  const double mean_offset = sum.first / sum.mass;
  const double variance = std::max(0.0, sum.second / sum.mass - mean_offset * mean_offset);
  const double y_deviation = y - setting.prior_mean;
  const double log_evidence_y =
      -0.5 * (y_deviation * y_deviation / (v + pz) + std::log(v + pz) + log_2pi);
  const double log_channel_norm = -0.5 * (std::log(predictive_variance) + log_2pi);
  if (!std::isfinite(mu_y + mean_offset) || !std::isfinite(variance))
    throw outside_supported_range("the posterior mean or variance is not finite (" +
                                  format_number(mu_y + mean_offset) + ", " +
                                  format_number(variance) + "): outside supported range");
  return {mu_y + mean_offset, variance,
          log_evidence_y + log_channel_norm + sum.log_max + std::log(sum.mass), cells};
}

PosteriorModel::PosteriorModel(const ModuloEncoder& encoder, const DecoderSetting& setting)
    : posterior_(encoder), setting_(setting) {
  validate(setting);
}

}  // namespace modjscc::quadrature
