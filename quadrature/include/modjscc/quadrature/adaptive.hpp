#pragma once
/// \file
/// Globally adaptive Gauss–Kronrod (G10/K21) integration over a set of breakpoints.
///
/// Why not boost's recursive `gauss_kronrod::integrate`: it controls the error of each panel
/// relative to that panel, which over-refines negligible tails, and it cannot carry the error of
/// an inner integral. Here the panel rule is Boost's G10/K21 pair; panels are refined in rounds
/// (every panel whose error exceeds target/panels is halved), new panels are evaluated in
/// parallel when asked, and sums run in panel order, so the result is byte-identical for any
/// number of threads.

#include <algorithm>
#include <array>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <vector>

namespace modjscc::quadrature {

/// What an integrand returns: its value, and a bound on the error already in that value (the
/// error of an inner integral, zero for an exact integrand).
struct Sample {
  double value;
  double error;
};

struct AdaptiveOptions {
  double relative_tolerance = 1e-10;  ///< stop when error <= max(relative * |value|, absolute)
  double absolute_tolerance = 0.0;
  int max_panels = 4096;   ///< give up refining past this many panels (converged = false)
  bool parallel = false;   ///< evaluate panels with OpenMP
};

struct AdaptiveResult {
  double value = 0;
  double error = 0;  ///< |K21 - G10| summed over panels, plus the integrated inner errors
  long evaluations = 0;
  int panels = 0;
  bool converged = false;
};

namespace detail {

struct Panel {
  double lower, upper, value, error;
};

template <class F>
Panel kronrod_panel(const F& f, double lower, double upper) {
  using Kronrod = boost::math::quadrature::gauss_kronrod<double, 21>;
  using Gauss = boost::math::quadrature::gauss<double, 10>;
  const auto& x = Kronrod::abscissa();  // x[0] = 0; odd entries are the Gauss nodes
  const auto& wk = Kronrod::weights();
  const auto& wg = Gauss::weights();
  const double half = 0.5 * (upper - lower), mid = 0.5 * (upper + lower);
  std::array<double, 21> values;
  const Sample center = f(mid);
  values[0] = center.value;
  double inner = wk[0] * center.error;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const Sample plus = f(mid + half * x[i]), minus = f(mid - half * x[i]);
    values[2 * i - 1] = plus.value;
    values[2 * i] = minus.value;
    inner += wk[i] * (plus.error + minus.error);
  }
  double kronrod = wk[0] * values[0], gauss = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double pair = values[2 * i - 1] + values[2 * i];
    kronrod += wk[i] * pair;
    if (i % 2 == 1) gauss += wg[i / 2] * pair;
  }
  // QUADPACK's error estimate (qk21): |K - G| scaled by its size relative to the integrand's
  // mean absolute deviation `spread`, since K21 is far more accurate than G10 once they agree.
  const double mean = 0.5 * kronrod;
  double spread = wk[0] * std::abs(values[0] - mean);
  for (std::size_t i = 1; i < x.size(); ++i)
    spread += wk[i] * (std::abs(values[2 * i - 1] - mean) + std::abs(values[2 * i] - mean));
  double error = std::abs(kronrod - gauss);
  if (spread > 0 && error > 0) error = spread * std::min(1.0, std::pow(200.0 * error / spread, 1.5));
  const double rounding = 50 * std::numeric_limits<double>::epsilon() * std::abs(kronrod);
  return {lower, upper, half * kronrod, half * (std::max(error, rounding) + inner)};
}

}  // namespace detail

/// The integral of f over [breakpoints.front(), breakpoints.back()], with panels first split at
/// every breakpoint (sorted, duplicates dropped). f maps double to Sample and must be safe to
/// call concurrently when options.parallel is set.
template <class F>
AdaptiveResult integrate_adaptive(const F& f, std::vector<double> breakpoints,
                                  const AdaptiveOptions& options) {
  std::sort(breakpoints.begin(), breakpoints.end());
  breakpoints.erase(std::unique(breakpoints.begin(), breakpoints.end()), breakpoints.end());
  AdaptiveResult result;
  if (breakpoints.size() < 2) {
    result.converged = true;
    return result;
  }
  std::vector<std::pair<double, double>> pending;
  for (std::size_t i = 0; i + 1 < breakpoints.size(); ++i)
    pending.emplace_back(breakpoints[i], breakpoints[i + 1]);
  std::vector<detail::Panel> panels;
  const long evaluations_per_panel = 21;
  while (true) {
    std::vector<detail::Panel> fresh(pending.size());
    const long count = static_cast<long>(pending.size());
#pragma omp parallel for schedule(dynamic, 1) if (options.parallel && count > 1)
    for (long i = 0; i < count; ++i)
      fresh[i] = detail::kronrod_panel(f, pending[i].first, pending[i].second);
    result.evaluations += count * evaluations_per_panel;
    // Merge the new panels into place (refined panels were removed, their halves are fresh).
    std::vector<detail::Panel> merged;
    merged.reserve(panels.size() + fresh.size());
    std::merge(panels.begin(), panels.end(), fresh.begin(), fresh.end(), std::back_inserter(merged),
               [](const detail::Panel& a, const detail::Panel& b) { return a.lower < b.lower; });
    panels.swap(merged);
    double value = 0, error = 0;
    for (const auto& panel : panels) {
      value += panel.value;
      error += panel.error;
    }
    result.value = value;
    result.error = error;
    result.panels = static_cast<int>(panels.size());
    const double target = std::max(options.relative_tolerance * std::abs(value),
                                   options.absolute_tolerance);
    if (!(error > target)) {
      result.converged = true;
      return result;
    }
    // Every panel above target/n is halved: if none were, the total would meet the target.
    const double threshold = target / static_cast<double>(panels.size());
    pending.clear();
    std::vector<detail::Panel> kept;
    for (const auto& panel : panels) {
      const double mid = 0.5 * (panel.lower + panel.upper);
      const bool splittable = panel.lower < mid && mid < panel.upper;
      if (panel.error > threshold && splittable) {
        pending.emplace_back(panel.lower, mid);
        pending.emplace_back(mid, panel.upper);
      } else {
        kept.push_back(panel);
      }
    }
    if (pending.empty() ||
        static_cast<long>(kept.size() + pending.size()) > options.max_panels)
      return result;  // not converged: error and value stand as the best available
    panels.swap(kept);
  }
}

}  // namespace modjscc::quadrature
