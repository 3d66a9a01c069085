#include "modjscc/core/normal.hpp"

#include <algorithm>
#include <boost/math/special_functions/erf.hpp>
#include <cmath>

namespace modjscc::normal {
namespace {

// Boost promotes double to long double inside erfc by default: slower, and not needed here.
using erfc_policy = boost::math::policies::policy<boost::math::policies::promote_double<false>>;
double erfc(double x) {
  return boost::math::erfc(x, erfc_policy());
}

constexpr double log_sqrt_2pi = 0.91893853320467274178;
constexpr double inv_sqrt2 = 0.70710678118654752440;
// Below this, erfc(-x/sqrt 2) nears the subnormal range; the asymptotic series of the Mills
// ratio is then exact to double precision with seven terms ((2n-1)!!/x^(2n) < 1e-17).
constexpr double asymptotic_threshold = -36.0;

double log_cdf_asymptotic(double x) {
  const double inv_x2 = 1.0 / (x * x);
  // Mills ratio series: Q(t)/phi(t) ~ (1/t) sum (-1)^n (2n-1)!! / t^(2n), t = -x.
  double term = 1.0, sum = 1.0;
  for (int n = 1; n <= 7; ++n) {
    term *= -(2.0 * n - 1.0) * inv_x2;
    sum += term;
  }
  return log_pdf(x) - std::log(-x) + std::log(sum);
}

}  // namespace

double log_pdf(double x) {
  return -0.5 * x * x - log_sqrt_2pi;
}

double pdf(double x) {
  return std::exp(log_pdf(x));
}

double log_cdf(double x) {
  if (std::isnan(x)) return x;
  if (x == infinity) return 0.0;
  if (x == -infinity) return -infinity;
  if (x < asymptotic_threshold) return log_cdf_asymptotic(x);
  if (x < -1.0) return std::log(0.5 * erfc(-x * inv_sqrt2));
  return std::log1p(-0.5 * erfc(x * inv_sqrt2));
}

double log1m_exp(double t) {
  if (t > -0.6931471805599453) return std::log(-std::expm1(t));
  return std::log1p(-std::exp(t));
}

double log_add_exp(double a, double b) {
  if (a == -infinity) return b;
  if (b == -infinity) return a;
  const double hi = std::max(a, b);
  return hi + std::log1p(std::exp(std::min(a, b) - hi));
}

namespace {

// log of the mass of a narrow interval, where the difference of two tails would cancel:
// phi(mid) times the 8-point Gauss–Legendre integral of exp(-(x^2 - mid^2)/2) over [a, b],
// which varies by less than e^(1/2) there and is integrated to full precision.
double log_narrow_interval_mass(double a, double b) {
  static constexpr double nodes[4] = {0.18343464249564980494, 0.52553240991632898582,
                                      0.79666647741362673959, 0.96028985649753623168};
  static constexpr double weights[4] = {0.36268378337836198297, 0.31370664587788728734,
                                        0.22238103445337447054, 0.10122853629037625915};
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  double sum = 0;
  for (int i = 0; i < 4; ++i)
    for (double x : {mid - half * nodes[i], mid + half * nodes[i]})
      sum += weights[i] * std::exp(-0.5 * (x - mid) * (x + mid));
  return log_pdf(mid) + std::log(half * sum);
}

}  // namespace

double log_interval_mass(double a, double b) {
  if (!(a < b)) return -infinity;
  if (std::isfinite(a) && std::isfinite(b) && (b - a) * std::max(std::abs(a), std::abs(b)) < 0.5 &&
      b - a < 0.5)
    return log_narrow_interval_mass(a, b);
  if (a >= 0.0) {  // both ends in the upper tail: Q(a) - Q(b)
    const double log_qa = log_survival(a);
    return log_qa + log1m_exp(log_survival(b) - log_qa);
  }
  if (b <= 0.0) {  // both ends in the lower tail: Phi(b) - Phi(a)
    const double log_pb = log_cdf(b);
    return log_pb + log1m_exp(log_cdf(a) - log_pb);
  }
  // a < 0 < b: 1 - Phi(a) - Q(b), both terms at most 1/2, no cancellation.
  const double outside =
      0.5 * erfc(-a * inv_sqrt2) + (b == infinity ? 0.0 : 0.5 * erfc(b * inv_sqrt2));
  return std::log1p(-outside);
}

TruncatedMoments truncated_moments(double a, double b) {
  const double log_mass = log_interval_mass(a, b);
  // Density ratios phi(end)/mass; an infinite end contributes zero (and so does end*phi(end)).
  const double ratio_a = std::isinf(a) ? 0.0 : std::exp(log_pdf(a) - log_mass);
  const double ratio_b = std::isinf(b) ? 0.0 : std::exp(log_pdf(b) - log_mass);
  const double weighted_a = std::isinf(a) ? 0.0 : a * ratio_a;
  const double weighted_b = std::isinf(b) ? 0.0 : b * ratio_b;
  double mean = ratio_a - ratio_b;
  double variance = 1.0 + weighted_a - weighted_b - mean * mean;
  // Rounding can push the moments a hair outside what a distribution on [a, b] allows.
  mean = std::clamp(mean, a, b);
  const double width = b - a;
  variance = std::clamp(variance, 0.0, std::isfinite(width) ? 0.25 * width * width : 1.0);
  return {log_mass, mean, variance};
}

}  // namespace modjscc::normal
