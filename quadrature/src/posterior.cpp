#include "modjscc/quadrature/posterior.hpp"

#include <cmath>
#include <limits>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/normal.hpp"

namespace modjscc::quadrature {
namespace {

constexpr double log_2pi = 1.83787706640934548356;
// Cells whose mass is provably below e^-50 of the largest one are not summed.
constexpr double negligible_log_ratio = 50.0;
constexpr long max_cells = 200000;

double log_gaussian(double x, double variance) {
  return -0.5 * (x * x / variance + std::log(variance) + log_2pi);
}

// Running log-domain sums of the mixture: total mass, first and second moments relative to a
// fixed pivot (keeps the variance free of cancellation).
struct MixtureSum {
  double log_max = -std::numeric_limits<double>::infinity();
  double mass = 0, first = 0, second = 0;  // scaled by exp(-log_max)
  double pivot = 0;

  void add(double log_mass, double mean, double variance) {
    if (log_mass > log_max) {
      const double rescale = std::exp(log_max - log_mass);
      mass *= rescale;
      first *= rescale;
      second *= rescale;
      log_max = log_mass;
    }
    const double weight = std::exp(log_mass - log_max);
    const double offset = mean - pivot;
    mass += weight;
    first += weight * offset;
    second += weight * (variance + offset * offset);
  }
};

}  // namespace

PosteriorModel::PosteriorModel(const ModuloEncoder& encoder, const DecoderSetting& setting)
    : encoder_(encoder), setting_(setting) {
  require_finite("prior_mean", setting.prior_mean);
  require_positive("prior_variance", setting.prior_variance);
  require_positive("pz", setting.pz);
  require_positive("p_enc", setting.p_enc);
  require_positive("snr", setting.snr);
  scale_ = std::sqrt(setting.p_enc);
  gain_ = encoder.beta() / scale_;
  noise_variance_ = 1.0 / setting.snr;
}

PosteriorMoments PosteriorModel::moments(double b, double y) const {
  require_finite("b", b);
  require_finite("y", y);
  // Prior times SI: N(x; mu_y, v_y), with evidence N(y; mu, v + P_Z).
  const double v = setting_.prior_variance, pz = setting_.pz;
  const double v_y = v * pz / (v + pz);
  const double mu_y = v_y * (setting_.prior_mean / v + y / pz);
  const double log_evidence_y = log_gaussian(y - setting_.prior_mean, v + pz);
  // Times the channel on a cell: b = c_k + gain*x + N.
  const double predictive_variance = noise_variance_ + gain_ * gain_ * v_y;
  const double v_post = v_y * noise_variance_ / predictive_variance;
  const double sd_post = std::sqrt(v_post), sd_y = std::sqrt(v_y);
  // Upper bound of any cell's log mass given only its prior mass: the channel density is at most
  // 1/sqrt(2 pi sigma^2).
  const double channel_bound = -0.5 * (std::log(noise_variance_) + log_2pi);

  MixtureSum sum;
  sum.pivot = mu_y;
  int cells = 0;
  auto add_cell = [&](long k) {
    const double lower = scale_ * encoder_.cell_lower(k), upper = scale_ * encoder_.cell_upper(k);
    const double offset = encoder_.offset(k);
    const double residual = b - offset - gain_ * mu_y;
    const double m = mu_y + v_y * gain_ * residual / predictive_variance;
    const auto t = normal::truncated_moments((lower - m) / sd_post, (upper - m) / sd_post);
    sum.add(log_gaussian(residual, predictive_variance) + t.log_mass, m + sd_post * t.mean,
            v_post * t.variance);
    ++cells;
  };
  // Walk outwards from the cell holding mu_y; stop in each direction once a cell's prior mass
  // bound falls e^-50 below the best cell found (further cells have still less prior mass).
  const long centre = encoder_.cell_index(mu_y / scale_);
  add_cell(centre);
  for (int direction : {+1, -1}) {
    for (long k = centre + direction;; k += direction) {
      if (cells > max_cells)
        throw outside_supported_range("posterior needs more than " + std::to_string(max_cells) +
                                      " cells: outside supported range");
      const double lower = scale_ * encoder_.cell_lower(k), upper = scale_ * encoder_.cell_upper(k);
      const double prior_log_mass =
          normal::log_interval_mass((lower - mu_y) / sd_y, (upper - mu_y) / sd_y);
      if (prior_log_mass + channel_bound < sum.log_max - negligible_log_ratio) break;
      add_cell(k);
    }
  }
  const double mean_offset = sum.first / sum.mass;
  const double variance = std::max(0.0, sum.second / sum.mass - mean_offset * mean_offset);
  return {mu_y + mean_offset, variance, log_evidence_y + sum.log_max + std::log(sum.mass), cells};
}

}  // namespace modjscc::quadrature
