// The standard normal in the log domain (core/normal.hpp) against independent references:
// boost::math::erfc in long double (64-bit mantissa, exponent range to 1e-4951, so the tails
// down to x = -150 are representable) and Gauss-Kronrod integrals of the density.

#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/erf.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "modjscc/core/normal.hpp"

namespace {

namespace normal = modjscc::normal;
using GK = boost::math::quadrature::gauss_kronrod<double, 31>;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr long double sqrt2_l = 1.41421356237309504880168872420969808L;

// log Phi(x) from erfc in long double, from the tail that does not cancel.
double reference_log_cdf(double x) {
  const long double lx = x;
  if (x < 0) return static_cast<double>(std::log(0.5L * boost::math::erfc(-lx / sqrt2_l)));
  return static_cast<double>(std::log1p(-0.5L * boost::math::erfc(lx / sqrt2_l)));
}

// log(Phi(b) - Phi(a)) in long double, each end taken from the tail on its side.
double reference_log_mass(double a, double b) {
  const long double la = a, lb = b;
  if (a >= 0) {  // Q(a) - Q(b)
    const long double qa = 0.5L * boost::math::erfc(la / sqrt2_l);
    const long double qb = std::isinf(b) ? 0.0L : 0.5L * boost::math::erfc(lb / sqrt2_l);
    return static_cast<double>(std::log(qa - qb));
  }
  if (b <= 0) {  // Phi(b) - Phi(a)
    const long double pb = 0.5L * boost::math::erfc(-lb / sqrt2_l);
    const long double pa = std::isinf(a) ? 0.0L : 0.5L * boost::math::erfc(-la / sqrt2_l);
    return static_cast<double>(std::log(pb - pa));
  }
  const long double pa = std::isinf(a) ? 0.0L : 0.5L * boost::math::erfc(-la / sqrt2_l);
  const long double qb = std::isinf(b) ? 0.0L : 0.5L * boost::math::erfc(lb / sqrt2_l);
  return static_cast<double>(std::log1p(-(pa + qb)));
}

// The point of [a, b] nearest 0: the density is largest there.
double anchor(double a, double b) {
  return a > 0 ? a : (b < 0 ? b : 0.0);
}

// Moments of N(0,1) on [a, b] by quadrature of the density scaled by 1/phi(anchor).
struct QuadratureMoments {
  double log_mass, mean, variance;
};

QuadratureMoments quadrature_moments(double a, double b) {
  const double x0 = anchor(a, b);
  auto scaled = [x0](double x) { return std::exp(-0.5 * (x - x0) * (x + x0)); };
  const double tol = 1e-13;
  const double m0 = GK::integrate(scaled, a, b, 12, tol);
  const double m1 = GK::integrate([&](double x) { return (x - x0) * scaled(x); }, a, b, 12, tol);
  const double shift = x0 + m1 / m0;  // the mean
  const double m2 =
      GK::integrate([&](double x) { return (x - shift) * (x - shift) * scaled(x); }, a, b, 12, tol);
  const double log_mass = std::log(m0) - 0.5 * x0 * x0 - 0.91893853320467274178;
  return {log_mass, shift, m2 / m0};
}

TEST(LogCdf, MatchesLongDoubleErfcOnAGrid) {
  for (double x = -35.0; x <= 9.0; x += 0.0625) {
    const double ref = reference_log_cdf(x);
    EXPECT_NEAR(normal::log_cdf(x), ref, 1e-14 * std::abs(ref) + 1e-300) << "x = " << x;
  }
}

TEST(LogCdf, AsymptoticRegionMatchesLongDouble) {
  // Below x = -36 the library switches to the Mills-ratio series; long double erfc still
  // resolves Phi(-150) ~ 1e-4888.
  for (double x : {-36.0, -36.000001, -37.0, -40.0, -55.5, -80.0, -100.0, -150.0}) {
    const double ref = reference_log_cdf(x);
    ASSERT_TRUE(std::isfinite(ref)) << "x = " << x;
    const double value = normal::log_cdf(x);
    EXPECT_TRUE(std::isfinite(value)) << "x = " << x;
    EXPECT_NEAR(value, ref, 4e-16 * std::abs(ref)) << "x = " << x;
  }
}

TEST(LogCdf, FiniteAndMonotoneThroughTheTail) {
  double previous = -inf;
  for (double x = -1000.0; x <= 40.0; x += 0.01) {
    const double value = normal::log_cdf(x);
    ASSERT_TRUE(std::isfinite(value)) << "x = " << x;
    ASSERT_LE(value, 0.0) << "x = " << x;
    if (x < 8.0)
      ASSERT_GT(value, previous) << "x = " << x;
    else
      ASSERT_GE(value, previous) << "x = " << x;
    previous = value;
  }
  for (double x : {-1e4, -1e6, -1e150}) {
    EXPECT_TRUE(std::isfinite(normal::log_cdf(x))) << "x = " << x;
    EXPECT_LT(normal::log_cdf(x), normal::log_cdf(x / 2)) << "x = " << x;
  }
  // The leading term of the Mills-ratio series: log Phi(x) = log phi(x) - log(-x) - 1/x^2 + ...
  const double x = -1e4;
  EXPECT_NEAR(normal::log_cdf(x), normal::log_pdf(x) - std::log(-x) - 1.0 / (x * x),
              1e-14 * std::abs(normal::log_pdf(x)));
}

TEST(LogCdf, SpecialValues) {
  EXPECT_EQ(normal::log_cdf(inf), 0.0);
  EXPECT_EQ(normal::log_cdf(-inf), -inf);
  EXPECT_TRUE(std::isnan(normal::log_cdf(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_NEAR(normal::log_cdf(0.0), std::log(0.5), 1e-16);
  EXPECT_DOUBLE_EQ(normal::log_survival(3.0), normal::log_cdf(-3.0));
  EXPECT_NEAR(normal::pdf(0.0), 0.39894228040143267794, 1e-16);
  EXPECT_NEAR(normal::log_pdf(2.0), -2.0 - 0.91893853320467274178, 1e-15);
}

TEST(LogIntervalMass, TailsMatchLongDoubleAndQuadrature) {
  const std::vector<std::pair<double, double>> intervals = {
      {30, 31},     {-31, -30},   {8, 8.5},     {-8.5, -8},     {-40, -39}, {38, 40}, {100, 101},
      {-101, -100}, {36.5, 37.5}, {30, 30.001}, {-30.001, -30}, {5, 5.001}, {-1, 2},  {-2, 0.5},
      {-5, 5},      {0, 1},       {-1, 0},      {0.3, 0.301},   {-12, -11}, {12, 13}};
  for (const auto& [a, b] : intervals) {
    const double value = normal::log_interval_mass(a, b);
    const double ref = reference_log_mass(a, b);
    const double quad = quadrature_moments(a, b).log_mass;
    // A log-domain absolute error is a relative error of the mass.
    EXPECT_NEAR(value, ref, 1e-13 * std::max(1.0, std::abs(ref))) << "[" << a << ", " << b << "]";
    EXPECT_NEAR(value, quad, 1e-12 * std::max(1.0, std::abs(quad))) << "[" << a << ", " << b << "]";
  }
}

// normal.hpp promises log(Phi(b) - Phi(a)) "without cancellation", but for a narrow interval
// away from 0 the log-domain difference log Q(a) + log1m_exp(log Q(b) - log Q(a)) cancels in
// log Q(b) - log Q(a): [0.3, 0.3 + 1e-9] comes out with a relative error of 1.1e-7, and
// [5, 5 + 1e-7] with 2.7e-9 (reported as a library bug; enable once fixed).
TEST(LogIntervalMass, NarrowIntervalsKeepFullRelativeAccuracy) {
  for (const auto& [a, b] : std::vector<std::pair<double, double>>{
           {0.3, 0.3 + 1e-9}, {5, 5 + 1e-7}, {-5 - 1e-7, -5}, {2, 2 + 1e-6}}) {
    const double ref = reference_log_mass(a, b);
    EXPECT_NEAR(normal::log_interval_mass(a, b), ref, 1e-12 * std::abs(ref))
        << "[" << a << ", " << b << "]";
  }
}

TEST(LogIntervalMass, InfiniteEndsAndDegenerateIntervals) {
  EXPECT_NEAR(normal::log_interval_mass(-inf, inf), 0.0, 1e-16);
  for (double x : {-50.0, -30.0, -3.0, 0.0, 2.5, 30.0, 50.0}) {
    EXPECT_NEAR(normal::log_interval_mass(-inf, x), normal::log_cdf(x),
                1e-14 * std::max(1.0, std::abs(normal::log_cdf(x))))
        << x;
    EXPECT_NEAR(normal::log_interval_mass(x, inf), normal::log_survival(x),
                1e-14 * std::max(1.0, std::abs(normal::log_survival(x))))
        << x;
  }
  EXPECT_EQ(normal::log_interval_mass(1.0, 1.0), -inf);
  EXPECT_EQ(normal::log_interval_mass(2.0, 1.0), -inf);
  // Symmetry of the density.
  for (double a : {-7.0, 0.5, 31.0})
    EXPECT_NEAR(normal::log_interval_mass(a, a + 1.5), normal::log_interval_mass(-a - 1.5, -a),
                1e-14 * std::max(1.0, std::abs(normal::log_interval_mass(a, a + 1.5))));
}

TEST(LogHelpers, Log1mExpAndLogAddExp) {
  for (double t : {-1e-300, -1e-12, -1e-5, -0.1, -0.69, -0.7, -1.0, -10.0, -40.0, -800.0}) {
    const long double lt = t;
    const long double ref = t > -0.5 ? std::log(-std::expm1(lt)) : std::log1p(-std::exp(lt));
    EXPECT_NEAR(normal::log1m_exp(t), static_cast<double>(ref),
                1e-15 * std::abs(static_cast<double>(ref)) + 1e-300)
        << "t = " << t;
  }
  EXPECT_EQ(normal::log_add_exp(-inf, 3.0), 3.0);
  EXPECT_EQ(normal::log_add_exp(-2.0, -inf), -2.0);
  EXPECT_NEAR(normal::log_add_exp(1000.0, 1000.0), 1000.0 + std::log(2.0), 1e-12);
  EXPECT_NEAR(normal::log_add_exp(-1000.0, -1001.0), -1000.0 + std::log1p(std::exp(-1.0)), 1e-12);
}

// The library forms mean = r_a - r_b and variance = 1 + a r_a - b r_b - mean^2 from the density
// ratios r = phi(end)/mass = exp(log_pdf(end) - log_mass). The ratios carry a relative rounding
// error of about eps*|log_mass|, and the variance loses the magnitude of its terms to
// cancellation in the tails. This is the error that formula cannot avoid, with headroom 64.
struct Conditioning {
  double mean, variance;
};

Conditioning conditioning(double a, double b, double log_mass, double mean) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  double ratios = 0, weighted = 0, largest_end = 0;
  for (double end : {a, b}) {
    if (std::isinf(end)) continue;
    const double r = std::exp(normal::log_pdf(end) - log_mass);
    ratios += r;
    weighted += std::abs(end) * r;
    largest_end = std::max(largest_end, std::abs(end));
  }
  // log_pdf(end) - log_mass: both terms of size |log_mass| + end^2/2, rounded.
  const double log_ratio_error = eps * (1.0 + std::abs(log_mass) + 0.5 * largest_end * largest_end);
  return {64 * (log_ratio_error * ratios + eps * std::abs(mean)),
          64 * (log_ratio_error * weighted + eps * (1.0 + weighted + mean * mean))};
}

TEST(TruncatedMoments, MatchQuadratureOnRandomIntervals) {
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> start(-12.0, 12.0),
      log_width(std::log(0.05), std::log(10.0));
  for (int i = 0; i < 400; ++i) {
    const double a = start(rng), b = a + std::exp(log_width(rng));
    const auto t = normal::truncated_moments(a, b);
    const auto q = quadrature_moments(a, b);
    const double width = b - a;
    EXPECT_NEAR(t.log_mass, q.log_mass, 1e-12 * std::max(1.0, std::abs(q.log_mass)))
        << "[" << a << ", " << b << "]";
    const Conditioning c = conditioning(a, b, q.log_mass, q.mean);
    EXPECT_NEAR(t.mean, q.mean, 1e-12 * width + c.mean) << "[" << a << ", " << b << "]";
    EXPECT_NEAR(t.variance, q.variance, 1e-10 * q.variance + c.variance)
        << "[" << a << ", " << b << "]";
    // In the bulk, where nothing cancels, the moments are accurate to ~1e-12 relative.
    if (std::abs(a) < 3 && std::abs(b) < 3 && width > 0.5) {
      EXPECT_NEAR(t.mean, q.mean, 1e-12 * std::max(1.0, width)) << "[" << a << ", " << b << "]";
      EXPECT_NEAR(t.variance, q.variance, 1e-11 * q.variance) << "[" << a << ", " << b << "]";
    }
    EXPECT_GE(t.mean, a);
    EXPECT_LE(t.mean, b);
    EXPECT_GE(t.variance, 0.0);
  }
}

TEST(TruncatedMoments, HalfLinesAndWholeLine) {
  const auto whole = normal::truncated_moments(-inf, inf);
  EXPECT_NEAR(whole.log_mass, 0.0, 1e-16);
  EXPECT_NEAR(whole.mean, 0.0, 1e-16);
  EXPECT_NEAR(whole.variance, 1.0, 1e-15);
  for (double a : {-30.0, -3.0, -0.5, 0.0, 1.0, 4.0, 10.0, 30.0}) {
    const auto upper = normal::truncated_moments(a, inf);
    const auto q = quadrature_moments(a, inf);
    EXPECT_NEAR(upper.log_mass, q.log_mass, 1e-12 * std::max(1.0, std::abs(q.log_mass))) << a;
    const Conditioning c = conditioning(a, inf, q.log_mass, q.mean);
    EXPECT_NEAR(upper.mean, q.mean, 1e-13 * std::abs(q.mean) + 1e-15 + c.mean) << a;
    EXPECT_NEAR(upper.variance, q.variance, 1e-10 * q.variance + c.variance) << a;
    // Mirror image on the lower half line.
    const auto lower = normal::truncated_moments(-inf, -a);
    EXPECT_NEAR(lower.mean, -upper.mean, 1e-13 * std::max(1.0, std::abs(upper.mean))) << a;
    EXPECT_NEAR(lower.variance, upper.variance, 1e-12 * upper.variance) << a;
  }
}

TEST(TruncatedMoments, StayInsideTheIntervalWhenTheMassUnderflows) {
  for (double a : {40.0, 100.0, 1000.0}) {
    const auto t = normal::truncated_moments(a, a + 1.0);
    const auto q = quadrature_moments(a, a + 1.0);
    EXPECT_TRUE(std::isfinite(t.log_mass));
    EXPECT_LT(t.log_mass, -700.0);  // exp() of it underflows
    EXPECT_NEAR(t.log_mass, q.log_mass, 1e-13 * std::abs(q.log_mass));
    EXPECT_GE(t.mean, a);
    EXPECT_LE(t.mean, a + 1.0);
    EXPECT_GE(t.variance, 0.0);
    EXPECT_LE(t.variance, 0.25);
    // The density falls like exp(-a (x - a)) across the cell: mean ~ a + 1/a, var ~ 1/a^2.
    const Conditioning c = conditioning(a, a + 1.0, q.log_mass, q.mean);
    EXPECT_NEAR(t.mean, q.mean, 1e-13 * a + c.mean) << a;
    EXPECT_NEAR(t.variance, q.variance, 1e-10 * q.variance + c.variance) << a;
    EXPECT_NEAR(q.mean, a + 1.0 / a, 3.0 / (a * a * a)) << a;
    const auto mirrored = normal::truncated_moments(-a - 1.0, -a);
    EXPECT_NEAR(mirrored.mean, -t.mean, 1e-12 * a);
  }
}

}  // namespace
