#pragma once
/// \file
/// Trapezoidal rule after the substitution x = centre + scale*sinh(s), halving the step until
/// two successive results agree.
///
/// For a bump at `centre` whose tails decay exponentially on the scale `scale` (a posterior
/// switching between two cells: sech-shaped), the map turns the tails into double-exponential
/// decay, and the trapezoidal rule converges geometrically, like exp(-c/h) for an integrand
/// analytic in a strip: a few dozen nodes give 1e-12. The nodes sit on the fixed grid s = k*h,
/// so sinh and cosh come from a table built once; the range [lower, upper] only selects nodes
/// (the integrand must be negligible beyond it).

#include <cmath>
#include <vector>

#include "modjscc/quadrature/adaptive.hpp"

namespace modjscc::quadrature {

struct SinhTrapezoidOptions {
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 0.0;
  int initial_level = 0;  ///< start with step 0.7 / 2^initial_level
};

namespace detail {

/// sinh and cosh on the finest grid s = k * 0.7 / 2^max_level, k = 0 .. s_max / step.
struct SinhTable {
  static constexpr int max_level = 7;
  static constexpr double coarsest_step = 0.7;
  static constexpr double s_max = 7.0;  // scale * sinh(7) = 548 scales: far beyond any reach
  std::vector<double> sinh_values, cosh_values;
  SinhTable();
  static const SinhTable& instance();
};

}  // namespace detail

/// The integral of f over [lower, upper] (lower <= centre <= upper, f negligible at both ends).
/// f maps double to double. The error estimate comes from the last two halvings (see below).
template <class F>
AdaptiveResult integrate_sinh_trapezoid(const F& f, double centre, double scale, double lower,
                                        double upper, const SinhTrapezoidOptions& options) {
  using detail::SinhTable;
  const SinhTable& table = SinhTable::instance();
  const double finest = SinhTable::coarsest_step / (1 << SinhTable::max_level);
  const long last = static_cast<long>(table.sinh_values.size()) - 1;
  // Finest-grid index range covering [lower, upper].
  const long k_low = -std::min(last, static_cast<long>(std::ceil(std::asinh((centre - lower) / scale) / finest)));
  const long k_high = std::min(last, static_cast<long>(std::ceil(std::asinh((upper - centre) / scale) / finest)));
  auto g = [&](long k) {
    const long index = k < 0 ? -k : k;
    const double sinh_value = k < 0 ? -table.sinh_values[index] : table.sinh_values[index];
    return f(centre + scale * sinh_value) * scale * table.cosh_values[index];
  };
  AdaptiveResult result;
  // Level m uses every stride-th finest node; each halving adds the odd multiples.
  int level = options.initial_level;
  long stride = 1L << (SinhTable::max_level - level);
  double sum = 0;
  for (long k = (k_low / stride) * stride; k <= k_high; k += stride) sum += g(k);
  result.evaluations = (k_high - (k_low / stride) * stride) / stride + 1;
  double estimate = sum * finest * static_cast<double>(stride);
  while (level < SinhTable::max_level) {
    ++level;
    stride /= 2;
    long first = (k_low / stride) * stride;
    if ((first / stride) % 2 == 0) first += stride;  // odd multiples of the new stride only
    for (long k = first; k <= k_high; k += 2 * stride) {
      sum += g(k);
      ++result.evaluations;
    }
    const double refined = sum * finest * static_cast<double>(stride);
    const double difference = std::abs(refined - estimate);
    result.value = refined;
    // |T(h) - T(2h)| is the error of T(2h). Once convergence is geometric, halving the step
    // squares the relative error; as in QUADPACK we claim only the power 1.5, with a factor 10
    // of safety: T(h) is off by at most difference * min(1, 10 sqrt(difference/|T|)).
    const double relative = difference / std::abs(refined);
    result.error = difference * std::min(1.0, 10.0 * std::sqrt(relative));
    estimate = refined;
    if (result.error <= std::max(options.relative_tolerance * std::abs(refined),
                                 options.absolute_tolerance)) {
      result.converged = true;
      break;
    }
  }
  result.panels = level;
  return result;
}

}  // namespace modjscc::quadrature
