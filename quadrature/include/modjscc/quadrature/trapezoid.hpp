#pragma once
/// \file
/// Trapezoidal rules with step halving, for smooth integrands negligible at both ends of the
/// range: there the trapezoidal rule converges geometrically (like exp(-c/h) for an integrand
/// analytic in a strip), far faster than its textbook O(h^2).
///
/// integrate_trapezoid: uniform nodes. integrate_sinh_trapezoid: nodes x = centre +
/// scale*sinh(k h), for a bump at `centre` whose tails decay exponentially on the scale `scale`
/// (a posterior switching between two cells: sech-shaped); the map turns the tails into
/// double-exponential decay, so a few dozen nodes give 1e-12. Its nodes sit on a fixed grid,
/// so sinh and cosh come from a table built once.

#include <algorithm>
#include <cmath>
#include <vector>

#include "modjscc/quadrature/adaptive.hpp"

namespace modjscc::quadrature {

struct TrapezoidOptions {
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 0.0;
  int initial_level = 0;  ///< start with the coarsest step / 2^initial_level (may be negative)
};

namespace detail {

// |T(h) - T(2h)| is the error of T(2h). Once convergence is geometric, halving the step squares
// the relative error. Where the two already agree to 1e-3 (the asymptotic regime), T(h) is
// taken to be off by 10 difference^2/|T|; before that, as in QUADPACK, only the power 1.5 is
// claimed: difference * min(1, 10 sqrt(difference/|T|)).
inline double halving_error(double refined, double previous) {
  const double difference = std::abs(refined - previous);
  if (difference == 0) return 0;
  const double relative = difference / std::abs(refined);
  if (relative < 1e-3) return 10.0 * difference * relative;
  return difference * std::min(1.0, 10.0 * std::sqrt(relative));
}

// Records the result of a halving; true when it meets the tolerance.
inline bool record_level(AdaptiveResult& result, double refined, double& previous, int level,
                         const TrapezoidOptions& options) {
  result.value = refined;
  result.error = halving_error(refined, previous);
  result.panels = level;
  previous = refined;
  result.converged = result.error <= std::max(options.relative_tolerance * std::abs(refined),
                                              options.absolute_tolerance);
  return result.converged;
}

/// sinh and cosh on the finest grid s = k * 0.5 / 2^max_level, k = 0 .. s_max / step.
struct SinhTable {
  static constexpr int max_level = 7;
  static constexpr double coarsest_step = 0.5;
  static constexpr double s_max = 7.0;  // scale * sinh(7) = 548 scales: beyond any reach
  std::vector<double> sinh_values, cosh_values;
  SinhTable();
  static const SinhTable& instance();
};

}  // namespace detail

/// The integral over [lower, upper] with uniform nodes, step `coarsest_step`/2^level, halved
/// (at most 7 times past the initial level) until the error estimate meets the tolerance.
/// `grid(first, step, count, values)` fills values[i] with the integrand at first + i*step: the
/// integrand is evaluated a whole grid at a time, so it can use recurrences along the grid.
template <class Grid>
AdaptiveResult integrate_trapezoid(const Grid& grid, double lower, double upper,
                                   double coarsest_step, const TrapezoidOptions& options) {
  AdaptiveResult result;
  const double step0 = std::ldexp(coarsest_step, -options.initial_level);
  long intervals = std::max(2L, static_cast<long>(std::ceil((upper - lower) / step0)));
  double step = (upper - lower) / static_cast<double>(intervals);
  thread_local std::vector<double> values;
  values.resize(static_cast<std::size_t>(intervals) + 1);
  grid(lower, step, intervals + 1, values.data());
  double sum = 0.5 * (values[0] + values[intervals]);
  for (long k = 1; k < intervals; ++k) sum += values[k];
  result.evaluations = intervals + 1;
  double estimate = sum * step;
  for (int level = 1; level <= 7; ++level) {
    values.resize(static_cast<std::size_t>(intervals));
    grid(lower + 0.5 * step, step, intervals, values.data());  // the midpoints
    for (long k = 0; k < intervals; ++k) sum += values[k];
    result.evaluations += intervals;
    intervals *= 2;
    step *= 0.5;
    if (detail::record_level(result, sum * step, estimate, level, options)) break;
  }
  return result;
}

/// The integral of f over [lower, upper] (lower <= centre <= upper) with nodes
/// centre + scale*sinh(k h), h = 0.5 / 2^level, halving h until the estimate meets the tolerance.
template <class F>
AdaptiveResult integrate_sinh_trapezoid(const F& f, double centre, double scale, double lower,
                                        double upper, const TrapezoidOptions& options) {
  using detail::SinhTable;
  const SinhTable& table = SinhTable::instance();
  const double finest = SinhTable::coarsest_step / (1 << SinhTable::max_level);
  const long last = static_cast<long>(table.sinh_values.size()) - 1;
  auto grid_index = [&](double distance) {
    return std::min(last, static_cast<long>(std::ceil(std::asinh(distance / scale) / finest)));
  };
  const long k_low = -grid_index(centre - lower), k_high = grid_index(upper - centre);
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
  for (long k = (k_low / stride) * stride; k <= k_high; k += stride) {
    sum += g(k);
    ++result.evaluations;
  }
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
    if (detail::record_level(result, sum * finest * static_cast<double>(stride), estimate, level,
                             options))
      break;
  }
  return result;
}

}  // namespace modjscc::quadrature
