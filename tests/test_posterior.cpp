// The exact posterior E[X | B, Y] (quadrature/posterior.hpp) against direct quadrature over x of
// p(x) p(y|x) p(b|x), with the encoder, its centroids and all three densities written here from
// scratch, split at the cell ends sqrt(P_enc) (k +- 1/2) Delta.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "modjscc/core/encoder.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/quadrature/posterior.hpp"
#include "reference_posterior.hpp"
#include "reference_quadrature.hpp"

namespace {

using modjscc::ModuloEncoder;
using modjscc::Representative;
using modjscc::quadrature::DecoderSetting;
using modjscc::quadrature::PosteriorModel;
using modjscc::test::Case;
using modjscc::test::centroid;
using modjscc::test::describe;
using modjscc::test::integrate_global;
using modjscc::test::log_2pi;
using modjscc::test::log_gaussian;

struct Posterior {
  double mean, variance, log_evidence;
};

// The posterior by quadrature over x.
class DirectPosterior {
 public:
  explicit DirectPosterior(const Case& c) : c_(c), scale_(std::sqrt(c.setting.p_enc)) {}

  // Digital offset of cell k of the normalized encoder: (alpha - beta) t_k.
  double offset(long k) const {
    double t = static_cast<double>(k) * c_.delta;
    if (c_.representative == Representative::centroid)
      t = k == 0 ? 0.0 : centroid((k - 0.5) * c_.delta, (k + 0.5) * c_.delta);
    return (c_.alpha - c_.beta) * t;
  }

  Posterior at(double b, double y, long* best_cell_distance = nullptr) const {
    const DecoderSetting& s = c_.setting;
    const double noise = 1.0 / s.snr, gain = c_.beta / scale_;
    // Where the prior-times-SI factor lives (used only to place the range and breakpoints).
    const double v_y = 1.0 / (1.0 / s.prior_variance + 1.0 / s.pz);
    const double mu_y = v_y * (s.prior_mean / s.prior_variance + y / s.pz);
    const double sd_y = std::sqrt(v_y);
    const double v_post = 1.0 / (1.0 / v_y + gain * gain / noise), sd_post = std::sqrt(v_post);
    const double lo = mu_y - 30.0 * sd_y, hi = mu_y + 30.0 * sd_y;
    const double width = scale_ * c_.delta;
    const long k_lo = std::lround(lo / width), k_hi = std::lround(hi / width);

    // The integrand's log: the three densities, with the encoder applied to x/sqrt(P_enc).
    auto log_joint = [&](double x, long k, double c) {
      (void)k;
      const double f = c + c_.beta * x / scale_;
      return log_gaussian(x, s.prior_mean, s.prior_variance) + log_gaussian(y, x, s.pz) +
             log_gaussian(b, f, noise);
    };
    struct CellPlan {
      long k;
      double lower, upper, offset, peak, bound;
    };
    std::vector<CellPlan> cells;
    double best = -std::numeric_limits<double>::infinity();
    double best_x = mu_y;
    for (long k = k_lo; k <= k_hi; ++k) {
      const double lower = std::max((k - 0.5) * width, lo), upper = std::min((k + 0.5) * width, hi);
      if (!(lower < upper)) continue;
      const double c = offset(k);
      // An upper bound of the integrand on the cell: each concave factor at its own maximum.
      const double prior_si_peak = std::clamp(mu_y, lower, upper);
      double bound = log_gaussian(prior_si_peak, s.prior_mean, s.prior_variance) +
                     log_gaussian(y, prior_si_peak, s.pz);
      double channel_peak = prior_si_peak;
      if (gain != 0.0) channel_peak = std::clamp((b - c) / gain, lower, upper);
      bound += log_gaussian(b, c + gain * channel_peak, noise);
      // The peak of the product (for breakpoints only).
      const double m = v_post * (mu_y / v_y + gain * (b - c) / noise);
      cells.push_back({k, lower, upper, c, m, bound});
      const double at_peak = log_joint(std::clamp(m, lower, upper), k, c);
      if (at_peak > best) {
        best = at_peak;
        best_x = std::clamp(m, lower, upper);
      }
    }
    if (best_cell_distance) *best_cell_distance = std::lround(std::abs(best_x - mu_y) / sd_y);
    // Cells whose bound is e^-80 below the best point are left out.
    std::vector<double> points;
    for (const auto& cell : cells) {
      if (cell.bound < best - 80.0) continue;
      points.push_back(cell.lower);
      points.push_back(cell.upper);
      for (double m : {-12.0, -6.0, -3.0, -1.0, 0.0, 1.0, 3.0, 6.0, 12.0}) {
        const double p = cell.peak + m * sd_post;
        if (p > cell.lower && p < cell.upper) points.push_back(p);
      }
    }
    // Skipped cells contribute zero: the integrand is evaluated as 0 there.
    auto weight = [&](double x) {
      const long k = std::lround(x / width);
      const double c = offset_cached(k);
      return std::exp(log_joint(x, k, c) - best);
    };
    // Integrate piece by piece so that the skipped gaps are not integrated.
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    // Cell ends are breakpoints, so each piece lies in one cell; the gaps between included cells
    // are pieces of skipped cells, which we drop.
    std::vector<std::pair<double, double>> pieces;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const double mid = 0.5 * (points[i] + points[i + 1]);
      const long k = std::lround(mid / width);
      bool included = false;
      for (const auto& cell : cells)
        if (cell.k == k) included = cell.bound >= best - 80.0;
      if (included) pieces.emplace_back(points[i], points[i + 1]);
    }
    offsets_.clear();
    for (const auto& cell : cells) offsets_.push_back({cell.k, cell.offset});
    auto integrate = [&](auto&& f, double relative, double absolute) {
      double value = 0;
      for (const auto& [a, z] : pieces)
        value += integrate_global(f, {a, z}, relative, absolute / pieces.size()).value;
      return value;
    };
    const double m0 = integrate(weight, 1e-13, 0.0);
    const double shift = std::clamp(mu_y, lo, hi);
    const double m1 =
        integrate([&](double x) { return (x - shift) * weight(x); }, 1e-13, 1e-14 * m0 * sd_y);
    const double mean = shift + m1 / m0;
    const double m2 = integrate([&](double x) { return (x - mean) * (x - mean) * weight(x); },
                                1e-12, 1e-15 * m0 * v_post);
    return {mean, m2 / m0, best + std::log(m0)};
  }

 private:
  double offset_cached(long k) const {
    for (const auto& [index, value] : offsets_)
      if (index == k) return value;
    return offset(k);
  }

  Case c_;
  double scale_;
  mutable std::vector<std::pair<long, double>> offsets_;
};

Case random_case(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  Case c;
  c.alpha = -3.0 + 6.0 * unit(rng);
  const double u = unit(rng);
  c.beta = u < 0.15 ? 0.0 : (u < 0.2 ? c.alpha : -3.0 + 6.0 * unit(rng));
  c.delta = log_uniform(0.3, 8.0);
  c.representative = unit(rng) < 0.5 ? Representative::lattice : Representative::centroid;
  c.setting.prior_mean = -3.0 + 6.0 * unit(rng);
  c.setting.prior_variance = log_uniform(0.1, 10.0);
  c.setting.pz = c.setting.prior_variance * log_uniform(1e-3, 30.0);
  // The sensor's normalization is near the prior variance in the simulators, but need not be.
  c.setting.p_enc = c.setting.prior_variance * log_uniform(0.3, 3.0);
  c.setting.snr = log_uniform(0.1, 1e4);
  return c;
}

// (b, y) from the model: X from the prior, or (sometimes) b pushed off the model.
std::pair<double, double> random_observation(const Case& c, const ModuloEncoder& encoder,
                                             std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const DecoderSetting& s = c.setting;
  const double x = s.prior_mean + std::sqrt(s.prior_variance) * gauss(rng);
  const double y = x + std::sqrt(s.pz) * gauss(rng);
  double b = encoder(x / std::sqrt(s.p_enc)) + gauss(rng) / std::sqrt(s.snr);
  if (unit(rng) < 0.2) b += -2.0 + 4.0 * unit(rng);
  return {b, y};
}

TEST(Posterior, MatchesDirectQuadratureAtRandomSettingsAndObservations) {
  std::mt19937_64 rng(8675309);
  int checked = 0, with_beta_zero = 0, centroid_cases = 0;
  for (int setting_index = 0; setting_index < 40; ++setting_index) {
    const Case c = random_case(rng);
    const ModuloEncoder encoder(c.alpha, c.beta, c.delta, c.representative);
    const PosteriorModel model(encoder, c.setting);
    const DirectPosterior direct(c);
    with_beta_zero += c.beta == 0.0;
    centroid_cases += c.representative == Representative::centroid;
    for (int j = 0; j < 5; ++j) {
      const auto [b, y] = random_observation(c, encoder, rng);
      SCOPED_TRACE(describe(c) + ", b " + std::to_string(b) + ", y " + std::to_string(y));
      long distance = 0;
      const Posterior ref = direct.at(b, y, &distance);
      ASSERT_LT(distance, 20) << "the reference range must hold the posterior";
      const auto got = model.moments(b, y);
      const double sd = std::sqrt(ref.variance);
      EXPECT_NEAR(got.mean, ref.mean, 1e-10 * std::abs(ref.mean) + 1e-9 * sd);
      EXPECT_NEAR(got.variance, ref.variance, 1e-9 * ref.variance);
      EXPECT_NEAR(got.log_evidence, ref.log_evidence,
                  1e-10 * std::max(1.0, std::abs(ref.log_evidence)));
      EXPECT_EQ(model.mean(b, y), got.mean);
      EXPECT_GE(got.cells, 1);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 200);
  EXPECT_GT(with_beta_zero, 0);
  EXPECT_GT(centroid_cases, 0);
}

TEST(Posterior, LinearEncoderGivesTheGaussianPosterior) {
  // alpha = beta: B = g X + N with g = beta/sqrt(P_enc), so (X, Y, B) is jointly Gaussian.
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 60; ++i) {
    DecoderSetting s;
    s.prior_mean = -2.0 + 4.0 * unit(rng);
    s.prior_variance = 0.2 + 5.0 * unit(rng);
    s.pz = 0.01 + 3.0 * unit(rng);
    s.p_enc = 0.3 + 3.0 * unit(rng);
    s.snr = std::pow(10.0, -1.0 + 4.0 * unit(rng));
    const double beta = -2.0 + 4.0 * unit(rng);
    const double delta = 0.3 + 5.0 * unit(rng);
    const Representative representative =
        i % 2 ? Representative::centroid : Representative::lattice;
    const PosteriorModel model(ModuloEncoder(beta, beta, delta, representative), s);
    const double g = beta / std::sqrt(s.p_enc), noise = 1.0 / s.snr;
    const double b = -3.0 + 6.0 * unit(rng), y = s.prior_mean - 2.0 + 4.0 * unit(rng);
    const double precision = 1.0 / s.prior_variance + 1.0 / s.pz + g * g / noise;
    const double mean = (s.prior_mean / s.prior_variance + y / s.pz + g * b / noise) / precision;
    // Evidence: (Y, B) ~ N((mu, g mu), [[v + pz, g v], [g v, g^2 v + noise]]).
    const double c11 = s.prior_variance + s.pz, c12 = g * s.prior_variance,
                 c22 = g * g * s.prior_variance + noise;
    const double det = c11 * c22 - c12 * c12;
    const double dy = y - s.prior_mean, db = b - g * s.prior_mean;
    const double quad = (c22 * dy * dy - 2 * c12 * dy * db + c11 * db * db) / det;
    const double log_evidence = -0.5 * (quad + std::log(det)) - log_2pi;
    const auto got = model.moments(b, y);
    SCOPED_TRACE("case " + std::to_string(i));
    EXPECT_NEAR(got.mean, mean, 1e-11 * (std::abs(mean) + 1.0 / std::sqrt(precision)));
    EXPECT_NEAR(got.variance, 1.0 / precision, 1e-10 / precision);
    EXPECT_NEAR(got.log_evidence, log_evidence, 1e-11 * std::max(1.0, std::abs(log_evidence)));
  }
}

TEST(Posterior, HighSnrPicksTheCellAndTheResidual) {
  // At 60 dB the channel pins f(x) to b: the posterior collapses to the preimage in the cell the
  // SI points to, with sd about sqrt(P_enc)/(|beta| sqrt(SNR)). (The other preimages,
  // x = (b + k)/1.5 in cell k, are 0.67 away: 10 SI standard deviations.)
  DecoderSetting s;
  s.prior_mean = 0.0;
  s.prior_variance = 1.0;
  s.pz = 0.005;
  s.p_enc = 1.0;
  s.snr = 1e6;
  const ModuloEncoder encoder(0.5, 1.5, 1.0);
  const PosteriorModel model(encoder, s);
  const double x = 1.3;  // cell 1
  const double b = encoder(x), y = 1.3;
  const auto got = model.moments(b, y);
  EXPECT_NEAR(got.mean, x, 5e-3);
  EXPECT_NEAR(std::sqrt(got.variance), 1.0 / (1.5 * 1e3), 1e-4);
  const DirectPosterior direct({0.5, 1.5, 1.0, Representative::lattice, s});
  const Posterior ref = direct.at(b, y);
  EXPECT_NEAR(got.mean, ref.mean, 1e-12);
  EXPECT_NEAR(got.variance, ref.variance, 1e-9 * ref.variance);
}

TEST(Posterior, RejectsInvalidSettingsAndObservations) {
  const ModuloEncoder encoder(1.0, 0.5, 2.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto with = [](auto mutate) {
    DecoderSetting s;
    mutate(s);
    return s;
  };
  EXPECT_THROW(PosteriorModel(encoder, with([](DecoderSetting& s) { s.prior_variance = 0; })),
               modjscc::invalid_parameter);
  EXPECT_THROW(PosteriorModel(encoder, with([](DecoderSetting& s) { s.pz = -1; })),
               modjscc::invalid_parameter);
  EXPECT_THROW(PosteriorModel(encoder, with([&](DecoderSetting& s) { s.p_enc = nan; })),
               modjscc::invalid_parameter);
  EXPECT_THROW(PosteriorModel(encoder, with([&](DecoderSetting& s) { s.snr = inf; })),
               modjscc::invalid_parameter);
  EXPECT_THROW(PosteriorModel(encoder, with([&](DecoderSetting& s) { s.prior_mean = nan; })),
               modjscc::invalid_parameter);
  const PosteriorModel model(encoder, DecoderSetting{});
  EXPECT_THROW(model.moments(nan, 0.0), modjscc::invalid_parameter);
  EXPECT_THROW(model.moments(0.0, inf), std::invalid_argument);
  EXPECT_NO_THROW(model.moments(1e3, -1e3));
}

}  // namespace
