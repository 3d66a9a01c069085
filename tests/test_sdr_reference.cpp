// The key acceptance test of the SDR engine: an independent computation of the distortion.
//
// The engine (quadrature/src/sdr.cpp) integrates in rotated coordinates d = B - beta*Y,
// e = (beta s2 B + sigma2 Y)/S, with the within-cell variances and the cell confusion in closed
// form. The reference here works in the original observations instead:
//
//     D = E[Var(X | B, Y)] = integral dy integral db  p(b, y) Var(X | b, y),
//
// with p(b, y) = exp(log_evidence) and Var from PosteriorModel::moments (the decoder a simulator
// uses), in the normalized setting (prior N(0, 1), P_Z = s2, P_enc = 1). Both integrals are
// globally adaptive over panels of boost's Gauss-Kronrod 31-point rule, bisecting the panel with
// the largest |K31 - G15| until the sum meets the tolerance. The breakpoints follow the
// structure of the problem: inner (b), the images c_k + beta*(k +- 1/2)Delta of the cell ends
// for the cells with prior weight given y, +- 3 and 10 channel-noise sd; outer (y), the points
// where mu_y = y/(1 + s2) crosses a cell end, +- 3 posterior widths.
//
// This file builds twice: the fast executable runs a handful of points, the slow one
// (MODJSCC_SLOW_TESTS) the random sweep and the long Monte Carlo runs.

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "modjscc/core/closed_forms.hpp"
#include "modjscc/core/encoder.hpp"
#include "modjscc/core/setting.hpp"
#include "modjscc/quadrature/posterior.hpp"
#include "modjscc/quadrature/sdr.hpp"
#include "reference_quadrature.hpp"

namespace {

using modjscc::ModuloEncoder;
using modjscc::Representative;
using modjscc::Setting;
using modjscc::quadrature::DecoderSetting;
using modjscc::quadrature::PosteriorModel;
using modjscc::quadrature::SdrOptions;
using modjscc::quadrature::SdrResult;
using modjscc::quadrature::SdrStatus;
using modjscc::test::Integral;
using modjscc::test::integrate_global;
using modjscc::test::thinned;

// ---------------------------------------------------------------------------------------------
// The reference distortion.

struct Reference {
  double distortion = 0;
  double error = 0;  ///< outer quadrature error plus the (relative) inner tolerance
  bool converged = false;
};

Reference reference_distortion(const ModuloEncoder& encoder, double s2, double snr,
                               double inner_tolerance = 1e-11, double outer_tolerance = 1e-10) {
  DecoderSetting normalized;
  normalized.prior_mean = 0.0;
  normalized.prior_variance = 1.0;
  normalized.pz = s2;
  normalized.p_enc = 1.0;
  normalized.snr = snr;
  const PosteriorModel model(encoder, normalized);
  const double sigma = 1.0 / std::sqrt(snr), beta = encoder.beta();
  const double vy = s2 / (1.0 + s2), sdy = std::sqrt(vy);
  const double sd_y_marginal = std::sqrt(1.0 + s2);
  constexpr double prior_reach = 8.0;   // cells beyond mu_y +- 8 sd_y carry < e^-32
  constexpr double noise_reach = 10.0;  // channel noise beyond 10 sd: < e^-50
  constexpr double y_reach = 9.0;       // the SI marginal beyond 9 sd: < e^-40
  constexpr double log_sqrt_2pi = 0.91893853320467274178;
  // No encoder beats two-sided SI: D >= 1/((1 + 1/s2)(1 + SNR)). It scales an absolute floor of
  // the inner tolerance, so that inner integrals deep in the SI tails are not refined to full
  // relative accuracy; the floor integrates over y to inner_tolerance * (that bound) <= that of D.
  const double distortion_floor = 1.0 / ((1.0 + 1.0 / s2) * (1.0 + snr));
  bool all_converged = true;

  auto inner = [&](double y) {
    const double mu_y = y / (1.0 + s2);
    const double lo = mu_y - prior_reach * sdy, hi = mu_y + prior_reach * sdy;
    std::vector<double> points;
    double b_min = std::numeric_limits<double>::infinity(), b_max = -b_min;
    for (long k = encoder.cell_index(lo); k <= encoder.cell_index(hi); ++k) {
      const double lower = encoder.cell_lower(k), upper = encoder.cell_upper(k);
      const double from = std::max(lower, lo), to = std::min(upper, hi);
      if (!(from < to)) continue;
      const double c = encoder.offset(k);
      b_min = std::min({b_min, c + beta * from, c + beta * to});
      b_max = std::max({b_max, c + beta * from, c + beta * to});
      for (double edge : {c + beta * lower, c + beta * upper})
        for (double m : {-10.0, -3.0, 0.0, 3.0, 10.0}) points.push_back(edge + m * sigma);
      points.push_back(c + beta * std::clamp(mu_y, from, to));
    }
    const double from = b_min - noise_reach * sigma, to = b_max + noise_reach * sigma;
    points.push_back(from);
    points.push_back(to);
    points.erase(
        std::remove_if(points.begin(), points.end(), [&](double p) { return p < from || p > to; }),
        points.end());
    auto integrand = [&](double b) {
      const auto m = model.moments(b, y);
      return std::exp(m.log_evidence) * m.variance;
    };
    const double y_density =
        std::exp(-0.5 * y * y / (1.0 + s2) - std::log(sd_y_marginal) - log_sqrt_2pi);
    const Integral r = integrate_global(integrand, thinned(points, 5.0 * sigma), inner_tolerance,
                                        inner_tolerance * distortion_floor * y_density);
    if (!r.converged) all_converged = false;
    return r.value;
  };

  const double y_lo = -y_reach * sd_y_marginal, y_hi = y_reach * sd_y_marginal;
  const double width = (1.0 + s2) * std::sqrt(1.0 / (1.0 / vy + beta * beta * snr));
  std::vector<double> y_points{y_lo, y_hi};
  for (long k = encoder.cell_index(y_lo / (1.0 + s2)) - 1;
       k <= encoder.cell_index(y_hi / (1.0 + s2)) + 1; ++k)
    for (double end : {encoder.cell_lower(k), encoder.cell_upper(k)})
      for (double m : {-3.0, 0.0, 3.0}) {
        const double p = (1.0 + s2) * end + m * width;
        if (p > y_lo && p < y_hi) y_points.push_back(p);
      }
  const Integral outer = integrate_global(inner, thinned(y_points, width), outer_tolerance);
  return {outer.value, outer.error + inner_tolerance * outer.value,
          outer.converged && all_converged};
}

// ---------------------------------------------------------------------------------------------
// Points of the comparison.

struct Point {
  double snr_db, sir_db, delta, alpha, beta;  // sir_db = 10 log10(P_X/P_Z)
  Representative representative;
};

std::string describe(const Point& p) {
  std::ostringstream out;
  out.precision(17);
  out << "SNR " << p.snr_db << " dB, P_X/P_Z " << p.sir_db << " dB, Delta " << p.delta << ", alpha "
      << p.alpha << ", beta " << p.beta << ", " << modjscc::to_string(p.representative);
  return out.str();
}

Setting setting_of(const Point& p) {
  return Setting::from_snr_db(1.0, std::pow(10.0, -p.sir_db / 10.0), p.snr_db);
}

ModuloEncoder encoder_of(const Point& p) {
  return ModuloEncoder(p.alpha, p.beta, p.delta, p.representative);
}

// SNR -10..40 dB, P_X/P_Z -10..30 dB, Delta 0.3..20 (log-uniform), |alpha|, |beta| <= 10.
// The reference's cost grows like (outer pieces) x (cells with prior weight given y)^2 (inner
// pieces times the cells PosteriorModel sums) x (the channel resolution of an image edge): with
// P_Z > P_X, Delta < 1 and SNR > 20 dB one point takes minutes. Points above a cost budget are
// redrawn; that is a limit of the reference, not the engine (the fixed points cover 38 dB).
double reference_cost(const Point& p) {
  const double s2 = std::pow(10.0, -p.sir_db / 10.0), snr = std::pow(10.0, p.snr_db / 10.0);
  const double sd_y = std::sqrt(s2 / (1.0 + s2));
  const double outer = 18.0 / (std::sqrt(1.0 + s2) * p.delta) + 1.0;
  const double cells = 16.0 * sd_y / p.delta + 1.0;
  return outer * cells * cells *
         (1.0 + std::log2(1.0 + std::sqrt(snr) * std::abs(p.beta) * p.delta));
}

[[maybe_unused]] std::vector<Point> random_points(std::uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Point> points;
  while (static_cast<int>(points.size()) < count) {
    Point p;
    p.snr_db = -10.0 + 50.0 * unit(rng);
    p.sir_db = -10.0 + 40.0 * unit(rng);
    p.delta = 0.3 * std::pow(20.0 / 0.3, unit(rng));
    p.alpha = -10.0 + 20.0 * unit(rng);
    p.beta = -10.0 + 20.0 * unit(rng);
    p.representative = unit(rng) < 0.5 ? Representative::lattice : Representative::centroid;
    if (reference_cost(p) <= 5000.0) points.push_back(p);
  }
  return points;
}

struct Comparison {
  SdrResult engine;
  Reference reference;
  double relative_discrepancy;  // |D_engine - D_ref| / D_ref
};

[[maybe_unused]] Comparison compare(const Point& p, bool engine_parallel) {
  const Setting setting = setting_of(p);
  const ModuloEncoder encoder = encoder_of(p);
  SdrOptions options;
  options.parallel = engine_parallel;
  Comparison c;
  c.engine = modjscc::quadrature::sdr_modulo(encoder, setting, options);
  c.reference = reference_distortion(encoder, setting.si_noise_ratio(), setting.snr());
  c.relative_discrepancy =
      std::abs(c.engine.distortion - c.reference.distortion) / c.reference.distortion;
  return c;
}

// The acceptance criteria at one point.
void check(const Point& p, const Comparison& c) {
  SCOPED_TRACE(describe(p));
  const Setting setting = setting_of(p);
  ASSERT_TRUE(c.reference.converged) << "the reference itself did not converge";
  EXPECT_LT(c.reference.error, 2e-10 * c.reference.distortion);  // outer 1e-10 + inner 1e-11
  EXPECT_EQ(c.engine.status, SdrStatus::converged);
  EXPECT_TRUE(std::isfinite(c.engine.sdr));
  EXPECT_LE(c.relative_discrepancy, 1e-9)
      << "engine D = " << c.engine.distortion << ", reference D = " << c.reference.distortion;
  // The engine's error estimate (plus the reference's own) bounds the discrepancy in the SDR.
  const double reference_sdr = 1.0 / c.reference.distortion;
  const double reference_sdr_error = reference_sdr * c.reference.error / c.reference.distortion;
  EXPECT_LE(std::abs(c.engine.sdr - reference_sdr), c.engine.error_estimate + reference_sdr_error)
      << "engine SDR = " << c.engine.sdr << " +- " << c.engine.error_estimate
      << ", reference SDR = " << reference_sdr << " +- " << reference_sdr_error;
  // And the MMSE decoder never does worse than the SI alone.
  EXPECT_GE(reference_sdr, (1.0 + 1.0 / setting.si_noise_ratio()) * (1.0 - 1e-10));
}

// Points chosen to cover the conventions cheaply: the paper's centroid tuple at the authors'
// rho_c = 0.9, Kochman-Zamir, a pure quantizer (beta = 0), a near-linear encoder with many
// cells, and two corners of the random range.
[[maybe_unused]] std::vector<Point> fixed_points() {
  const double sir_rho09 = -10.0 * std::log10(modjscc::si_noise_ratio_from_correlation(0.9));
  return {
      {10.0, sir_rho09, 3.15, 0.8, -1.15, Representative::centroid},
      {20.0, 10.0, 2 * 2.25 / 1.05, 0.0, 1.05, Representative::lattice},
      {5.0, 0.0, 2.0, 1.0, 0.0, Representative::lattice},
      {15.0, 20.0, 0.5, 2.0, 1.5, Representative::lattice},
      {38.0, 28.0, 1.2, -6.0, 8.0, Representative::centroid},
      {-8.0, -8.0, 7.0, 9.0, -2.0, Representative::lattice},
  };
}

// The engine at requested tolerances 1e-7, 1e-9, 1e-11; each must converge within its request.
std::vector<SdrResult> at_tolerances(const Point& p) {
  std::vector<SdrResult> results;
  for (double tolerance : {1e-7, 1e-9, 1e-11}) {
    SdrOptions options;
    options.relative_tolerance = tolerance;
    results.push_back(modjscc::quadrature::sdr_modulo(encoder_of(p), setting_of(p), options));
    EXPECT_EQ(results.back().status, SdrStatus::converged) << tolerance;
    EXPECT_LE(results.back().relative_error_estimate, tolerance) << tolerance;
  }
  return results;
}

#if !MODJSCC_SLOW_TESTS

TEST(SdrReference, FixedPointsAgreeWithTheIndependentReference) {
  for (const Point& p : fixed_points()) {
    const Comparison c = compare(p, true);
    check(p, c);
  }
}

TEST(SdrReference, ToleranceConvergence) {
  // Tightening the requested tolerance converges, each result within its own estimate of the
  // tightest one, and all within their estimates of the independent reference.
  for (const Point& p : {fixed_points()[0], fixed_points()[3]}) {
    SCOPED_TRACE(describe(p));
    const std::vector<SdrResult> results = at_tolerances(p);
    const SdrResult& finest = results.back();
    for (std::size_t i = 0; i + 1 < results.size(); ++i)
      EXPECT_LE(std::abs(results[i].sdr - finest.sdr),
                results[i].error_estimate + finest.error_estimate)
          << "tolerance index " << i;
    EXPECT_LE(std::abs(results[0].sdr - finest.sdr), 1e-7 * finest.sdr);
    EXPECT_LE(std::abs(results[1].sdr - finest.sdr), 1e-9 * finest.sdr);
    // The reference at tighter tolerances.
    const Setting setting = setting_of(p);
    const Reference reference =
        reference_distortion(encoder_of(p), setting.si_noise_ratio(), setting.snr(), 1e-12, 1e-11);
    ASSERT_TRUE(reference.converged);
    EXPECT_LE(std::abs(finest.distortion - reference.distortion),
              1e-11 * reference.distortion + reference.error +
                  finest.relative_error_estimate * finest.distortion);
  }
}

#else  // MODJSCC_SLOW_TESTS

TEST(SdrReferenceSlow, RandomSweepAgreesWithTheIndependentReference) {
  const std::vector<Point> points = random_points(20240613, 80);
  std::vector<Comparison> results(points.size());
  // The engine runs one point at a time with its own threads; the references run in parallel.
  for (std::size_t i = 0; i < points.size(); ++i)
    results[i].engine =
        modjscc::quadrature::sdr_modulo(encoder_of(points[i]), setting_of(points[i]));
  const long count = static_cast<long>(points.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (long i = 0; i < count; ++i) {
    const Setting setting = setting_of(points[i]);
    results[i].reference =
        reference_distortion(encoder_of(points[i]), setting.si_noise_ratio(), setting.snr());
  }
  double worst = 0, worst_ratio = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    Comparison& c = results[i];
    c.relative_discrepancy =
        std::abs(c.engine.distortion - c.reference.distortion) / c.reference.distortion;
    worst = std::max(worst, c.relative_discrepancy);
    const double reference_sdr = 1.0 / c.reference.distortion;
    worst_ratio = std::max(
        worst_ratio,
        std::abs(c.engine.sdr - reference_sdr) /
            (c.engine.error_estimate + reference_sdr * c.reference.error / c.reference.distortion));
    check(points[i], c);
  }
  auto scientific = [](double value) {
    std::ostringstream out;
    out.precision(3);
    out << std::scientific << value;
    return out.str();
  };
  RecordProperty("points", static_cast<int>(points.size()));
  RecordProperty("max_relative_discrepancy", scientific(worst));
  RecordProperty("max_discrepancy_over_error_bound", scientific(worst_ratio));
}

TEST(SdrReferenceSlow, ToleranceConvergenceOnRandomPoints) {
  for (const Point& p : random_points(777, 12)) {
    SCOPED_TRACE(describe(p));
    const std::vector<SdrResult> results = at_tolerances(p);
    for (std::size_t i = 0; i + 1 < results.size(); ++i)
      EXPECT_LE(std::abs(results[i].sdr - results.back().sdr),
                results[i].error_estimate + results.back().error_estimate)
          << "tolerance index " << i;
  }
}

#endif  // MODJSCC_SLOW_TESTS

// ---------------------------------------------------------------------------------------------
// Monte Carlo: simulate (X, Z, N), decode with PosteriorModel::mean, compare the mean squared
// error with the engine's distortion. General powers exercise the normalization path.

struct MonteCarlo {
  double mse, standard_error;  // in units of P_X
};

MonteCarlo monte_carlo(const ModuloEncoder& encoder, const Setting& setting, long samples,
                       std::uint64_t seed) {
  const double px = setting.px(), pz = setting.pz(), snr = setting.snr();
  DecoderSetting decoder;
  decoder.prior_mean = 0.0;
  decoder.prior_variance = px;
  decoder.pz = pz;
  decoder.p_enc = px;
  decoder.snr = snr;
  const PosteriorModel model(encoder, decoder);
  // Draw everything first (one generator, a fixed order), then decode in parallel and sum per
  // fixed block: the result does not depend on the thread count.
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<double> x(samples), y(samples), b(samples);
  for (long i = 0; i < samples; ++i) {
    x[i] = std::sqrt(px) * gauss(rng);
    y[i] = x[i] + std::sqrt(pz) * gauss(rng);
    b[i] = encoder(x[i] / std::sqrt(px)) + gauss(rng) / std::sqrt(snr);
  }
  constexpr long block = 4096;
  const long blocks = (samples + block - 1) / block;
  std::vector<double> sum(blocks), sum_sq(blocks);
#pragma omp parallel for schedule(static)
  for (long j = 0; j < blocks; ++j) {
    double s = 0, s2 = 0;
    for (long i = j * block; i < std::min(samples, (j + 1) * block); ++i) {
      const double e = x[i] - model.mean(b[i], y[i]);
      s += e * e;
      s2 += e * e * e * e;
    }
    sum[j] = s;
    sum_sq[j] = s2;
  }
  double s = 0, s2 = 0;
  for (long j = 0; j < blocks; ++j) {
    s += sum[j];
    s2 += sum_sq[j];
  }
  const double n = static_cast<double>(samples);
  const double mean = s / n, variance = (s2 / n - mean * mean) * n / (n - 1);
  return {mean / px, std::sqrt(variance / n) / px};
}

void check_monte_carlo(const ModuloEncoder& encoder, const Setting& setting, long samples,
                       std::uint64_t seed) {
  const SdrResult engine = modjscc::quadrature::sdr_modulo(encoder, setting);
  const MonteCarlo mc = monte_carlo(encoder, setting, samples, seed);
  EXPECT_LE(std::abs(mc.mse - engine.distortion), 4.0 * mc.standard_error)
      << "Monte Carlo MSE " << mc.mse << " +- " << mc.standard_error << ", engine D "
      << engine.distortion;
  // The test has teeth: a few standard errors are a small fraction of D.
  EXPECT_LT(mc.standard_error, 0.01 * engine.distortion);
}

#if !MODJSCC_SLOW_TESTS

TEST(SdrMonteCarlo, PaperCentroidTupleAtRho09) {
  // 10^6 samples; P_X = 2.5 exercises the normalization by sqrt(P_enc).
  const double s2 = modjscc::si_noise_ratio_from_correlation(0.9);
  const ModuloEncoder encoder(0.8, -1.15, 3.15, Representative::centroid);
  check_monte_carlo(encoder, Setting::from_snr_db(2.5, 2.5 * s2, 10.0), 1000000, 1);
}

#else

TEST(SdrMonteCarloSlow, SeveralSettings) {
  // 2 x 10^6 samples each: a quantizer, Kochman-Zamir at high SNR, and a lattice encoder with
  // strong SI.
  check_monte_carlo(ModuloEncoder(1.0, 0.0, 2.0), Setting::from_snr_db(1.0, 1.0, 5.0), 2000000, 2);
  check_monte_carlo(ModuloEncoder(0.0, 1.05, 2 * 2.25 / 1.05),
                    Setting::from_snr_db(0.3, 0.03, 25.0), 2000000, 3);
  check_monte_carlo(ModuloEncoder(0.7, -1.4, 1.6), Setting::from_snr_db(4.0, 0.04, 15.0), 2000000,
                    4);
}

#endif

}  // namespace
