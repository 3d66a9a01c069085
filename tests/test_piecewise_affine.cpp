// The piecewise-affine encoder, its exact power, posterior and SDR: against the modulo engine on
// modulo encoders, and against independent adaptive integrals (Boost's Gauss-Kronrod, piece by
// piece) on random piecewise maps. The fast build checks a few SDRs, the slow one
// (MODJSCC_SLOW_TESTS) a random sweep.

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/normal.hpp"
#include "modjscc/core/piecewise_affine.hpp"
#include "modjscc/quadrature/piecewise_posterior.hpp"
#include "modjscc/quadrature/piecewise_sdr.hpp"
#include "modjscc/quadrature/posterior.hpp"
#include "modjscc/quadrature/power.hpp"
#include "modjscc/quadrature/sdr.hpp"
#include "reference_piecewise.hpp"
#include "reference_posterior.hpp"

#ifndef MODJSCC_SLOW_TESTS
#define MODJSCC_SLOW_TESTS 0
#endif

namespace {

using modjscc::AffinePiece;
using modjscc::ModuloEncoder;
using modjscc::PiecewiseAffineEncoder;
using modjscc::Representative;
using modjscc::quadrature::DecoderSetting;
using modjscc::test::integral;
using modjscc::test::reference_distortion;

// A random map of K pieces: breakpoints spread over [-3, 3], offsets and slopes of either sign.
PiecewiseAffineEncoder random_map(std::mt19937_64& rng, int pieces) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> breakpoints, offsets, slopes;
  double x = -3.0;
  for (int j = 0; j + 1 < pieces; ++j) breakpoints.push_back(x += 6.0 / pieces * (0.5 + unit(rng)));
  for (int j = 0; j < pieces; ++j) {
    offsets.push_back(4.0 * unit(rng) - 2.0);
    slopes.push_back(3.0 * unit(rng) - 1.5);
  }
  return PiecewiseAffineEncoder(breakpoints, offsets, slopes);
}

TEST(PiecewiseAffine, FromModuloIsTheModuloEncoderOnItsSupport) {
  for (Representative representative : {Representative::lattice, Representative::centroid}) {
    const ModuloEncoder modulo(0.75, -1.18, 3.2, representative);
    const PiecewiseAffineEncoder piecewise = PiecewiseAffineEncoder::from_modulo(modulo);
    EXPECT_EQ(piecewise.pieces().size(), 7u);  // cells -3..3 meet [-10.5, 10.5]
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> source(-10.5, 10.5);
    for (int i = 0; i < 1000; ++i) {
      const double x = source(rng);
      EXPECT_EQ(piecewise(x), modulo(x)) << x;  // the same offset and slope: bit for bit
    }
    EXPECT_EQ(piecewise.pieces().front().lower, -modjscc::normal::infinity);
    EXPECT_EQ(piecewise.pieces().back().upper, modjscc::normal::infinity);
  }
}

TEST(PiecewiseAffine, PowerOfAModuloEncoderIsTheModuloEnginesPower) {
  for (Representative representative : {Representative::lattice, Representative::centroid})
    for (double delta : {0.4, 1.7, 3.2, 8.0}) {
      const ModuloEncoder modulo(0.9, -1.3, delta, representative);
      const double expected = modjscc::quadrature::encoder_power(modulo);
      EXPECT_NEAR(modjscc::quadrature::encoder_power(PiecewiseAffineEncoder::from_modulo(modulo)),
                  expected, 1e-14 * expected)
          << delta;
    }
}

TEST(PiecewiseAffine, PowerEqualsAnIndependentIntegralOnRandomMaps) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const PiecewiseAffineEncoder map = random_map(rng, 1 + trial % 9);
    double expected = 0;
    for (const AffinePiece& p : map.pieces())
      expected += integral(
          [&](double x) {
            const double a = p.offset + p.slope * x;
            return a * a * std::exp(-0.5 * x * x) / std::sqrt(2 * M_PI);
          },
          p.lower, p.upper);
    EXPECT_NEAR(modjscc::quadrature::encoder_power(map), expected, 1e-12 * expected) << trial;
    EXPECT_NEAR(modjscc::quadrature::encoder_power(map.scaled(0.5)), 0.25 * expected,
                1e-12 * expected);
  }
}

TEST(PiecewisePosterior, OnAModuloEncoderItIsTheModuloPosterior) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const ModuloEncoder modulo(2 * unit(rng) - 1, 3 * unit(rng) - 1.5, 0.5 + 4 * unit(rng),
                               trial % 2 ? Representative::centroid : Representative::lattice);
    DecoderSetting setting;
    setting.prior_mean = unit(rng) - 0.5;
    setting.prior_variance = 0.5 + 2 * unit(rng);
    setting.pz = std::pow(10.0, -2 + 3 * unit(rng));
    setting.p_enc = 0.5 + unit(rng);
    setting.snr = std::pow(10.0, 3 * unit(rng));
    const double x = std::sqrt(setting.prior_variance) * (4 * unit(rng) - 2);
    const double y = x + std::sqrt(setting.pz) * (2 * unit(rng) - 1);
    const double b =
        modulo(x / std::sqrt(setting.p_enc)) + (2 * unit(rng) - 1) / std::sqrt(setting.snr);
    const auto expected = modjscc::quadrature::ModuloPosterior(modulo).moments(setting, b, y);
    // The decoder's prior reaches |x| / sqrt(P_enc) = 10.5 and beyond here: all of its cells.
    const auto got =
        modjscc::quadrature::PiecewisePosterior(PiecewiseAffineEncoder::from_modulo(modulo, 40.0))
            .moments(setting, b, y);
    const double sd = std::sqrt(expected.variance);
    EXPECT_NEAR(got.mean, expected.mean, 1e-11 * (sd + std::abs(expected.mean))) << trial;
    EXPECT_NEAR(got.variance, expected.variance, 1e-10 * expected.variance) << trial;
    EXPECT_NEAR(got.log_evidence, expected.log_evidence,
                1e-11 * (1 + std::abs(expected.log_evidence)))
        << trial;
  }
}

TEST(PiecewisePosterior, EqualsAnIndependentIntegralOnRandomMaps) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    const PiecewiseAffineEncoder map = random_map(rng, 1 + trial % 7);
    DecoderSetting setting;
    setting.prior_mean = unit(rng) - 0.5;
    setting.prior_variance = 0.5 + unit(rng);
    setting.pz = std::pow(10.0, -1.5 + 2 * unit(rng));
    setting.p_enc = 0.5 + unit(rng);
    setting.snr = std::pow(10.0, 2.5 * unit(rng));
    const double scale = std::sqrt(setting.p_enc);
    const double x = 2 * unit(rng) - 1;
    const double y = x + std::sqrt(setting.pz) * (2 * unit(rng) - 1);
    const double b = map(x / scale) + (2 * unit(rng) - 1) / std::sqrt(setting.snr);
    // The joint density p(x, b, y) piece by piece, and its moments in x.
    double mass = 0, first = 0, second = 0;
    for (const AffinePiece& p : map.pieces()) {
      auto density = [&](double t) {
        using modjscc::test::log_gaussian;
        return std::exp(log_gaussian(t, setting.prior_mean, setting.prior_variance) +
                        log_gaussian(y, t, setting.pz) +
                        log_gaussian(b, p.offset + p.slope * t / scale, 1 / setting.snr));
      };
      mass += integral(density, scale * p.lower, scale * p.upper);
      first += integral([&](double t) { return t * density(t); }, scale * p.lower, scale * p.upper);
      second +=
          integral([&](double t) { return t * t * density(t); }, scale * p.lower, scale * p.upper);
    }
    const double mean = first / mass, variance = second / mass - mean * mean;
    const auto got = modjscc::quadrature::PiecewisePosterior(map).moments(setting, b, y);
    EXPECT_NEAR(got.mean, mean, 1e-9 * std::sqrt(variance)) << trial;
    EXPECT_NEAR(got.variance, variance, 1e-8 * variance) << trial;
    EXPECT_NEAR(got.log_evidence, std::log(mass), 1e-10) << trial;
  }
}

TEST(PiecewiseAffine, BadPiecesAreRefusedNamingTheEntry) {
  auto refused = [](const std::vector<double>& breaks, const std::vector<double>& offsets,
                    const std::vector<double>& slopes, const std::string& name) {
    try {
      PiecewiseAffineEncoder(breaks, offsets, slopes);
      ADD_FAILURE() << "accepted; expected a refusal of " << name;
    } catch (const modjscc::invalid_parameter& error) {
      EXPECT_EQ(error.name(), name) << error.what();
    }
  };
  refused({0.0, -1.0}, {0, 1, 2}, {1, 1, 1}, "breakpoints[1]");
  refused({0.0, 0.0}, {0, 1, 2}, {1, 1, 1}, "breakpoints[1]");
  refused({NAN}, {0, 1}, {1, 1}, "breakpoints[0]");
  refused({0.0}, {0, INFINITY}, {1, 1}, "offsets[1]");
  refused({0.0}, {0, 1}, {1, 2e6}, "slopes[1]");
  refused({0.0}, {0, 1}, {1}, "slopes");
  refused({}, {0, 1}, {1, 1}, "breakpoints");
  refused({}, {}, {}, "pieces");
  EXPECT_THROW(PiecewiseAffineEncoder::from_modulo(ModuloEncoder(1, 0.5, 1e-3)),
               modjscc::outside_supported_range);
}

}  // namespace

namespace {

TEST(PiecewiseSdr, OnAModuloEncoderItIsTheModuloEngine) {
  struct Case {
    double alpha, beta, delta, pz, snr_db;
    Representative representative;
  };
  std::vector<Case> cases = {
      {0.75, -1.18, 3.2, 0.2346, 10, Representative::centroid},  // the paper's Fig. 2 tuple
      {0.3, 2.5, 1.0, 0.05, 20, Representative::lattice},
      {1.0, 1.0, 5.0, 1.0, 0, Representative::lattice},  // linear
  };
#if MODJSCC_SLOW_TESTS
  cases.push_back({0.9, 0.35, 2.2, 0.2346, 6, Representative::lattice});
  cases.push_back({0.1, 4.0, 0.6, 0.01, 30, Representative::lattice});
  cases.push_back({0.5, -2.0, 1.5, 0.111, 40, Representative::centroid});
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 16; ++i)
    cases.push_back({2 * unit(rng) - 1, 4 * unit(rng) - 2, 0.8 + 4 * unit(rng),
                     std::pow(10.0, -2 + 2 * unit(rng)), 30 * unit(rng),
                     i % 2 ? Representative::centroid : Representative::lattice});
#endif
  for (const Case& c : cases) {
    const ModuloEncoder modulo(c.alpha, c.beta, c.delta, c.representative);
    const modjscc::Setting setting = modjscc::Setting::from_snr_db(1.0, c.pz, c.snr_db);
    const auto expected = modjscc::quadrature::sdr_modulo(modulo, setting);
    const auto got =
        modjscc::quadrature::sdr_piecewise(PiecewiseAffineEncoder::from_modulo(modulo), setting);
    EXPECT_EQ(got.status, modjscc::quadrature::SdrStatus::converged) << c.delta;
    EXPECT_NEAR(got.sdr, expected.sdr, 1e-9 * expected.sdr)
        << "delta " << c.delta << " snr " << c.snr_db << " evaluations " << got.evaluations
        << " error " << got.relative_error_estimate;
    EXPECT_LE(got.relative_error_estimate, 1e-9);
  }
}

}  // namespace

namespace {

TEST(PiecewiseSdr, EqualsAnIndependentIntegralOnRandomMaps) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int trials = MODJSCC_SLOW_TESTS ? 6 : 2;
  for (int trial = 0; trial < trials; ++trial) {
    const PiecewiseAffineEncoder map = random_map(rng, 2 + trial % 5);
    const double s2 = std::pow(10.0, -1.5 + 1.5 * unit(rng));
    const double snr = std::pow(10.0, 0.5 + 1.5 * unit(rng));
    const auto got = modjscc::quadrature::sdr_piecewise(map, modjscc::Setting(1.0, s2, snr));
    const double expected = reference_distortion(map, s2, 1 / snr);
    EXPECT_NEAR(got.distortion, expected, 1e-9 * expected)
        << "trial " << trial << ": s2 " << s2 << ", snr " << snr;
    EXPECT_LE(got.relative_error_estimate, 1e-9);
  }
}

}  // namespace
