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
  int max_panels = 4096;  ///< give up refining past this many panels (converged = false)
  bool parallel = false;  ///< evaluate panels with OpenMP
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

// The Gauss-Kronrod pair with `points` Kronrod nodes on [-1, 1], from Boost's tables.
constexpr int kronrod_points = 21;

struct KronrodRule {
  static constexpr int size = kronrod_points;
  std::array<double, size> nodes, kronrod_weights, gauss_weights;  // gauss weight 0 off-Gauss
  KronrodRule() {
    constexpr int gauss_order = (size - 1) / 2;
    using Kronrod = boost::math::quadrature::gauss_kronrod<double, size>;
    using Gauss = boost::math::quadrature::gauss<double, gauss_order>;
    const auto& x = Kronrod::abscissa();  // x[0] = 0; Gauss nodes every other entry
    const auto& wk = Kronrod::weights();
    const auto& wg = Gauss::weights();
    // With an odd Gauss order, 0 and the even entries are Gauss nodes; else the odd entries.
    auto is_gauss = [&](std::size_t i) { return (i % 2 == 0) == (gauss_order % 2 == 1); };
    nodes[0] = 0.0;
    kronrod_weights[0] = wk[0];
    gauss_weights[0] = is_gauss(0) ? wg[0] : 0.0;
    for (std::size_t i = 1; i < x.size(); ++i) {
      nodes[2 * i - 1] = x[i];
      nodes[2 * i] = -x[i];
      kronrod_weights[2 * i - 1] = kronrod_weights[2 * i] = wk[i];
      gauss_weights[2 * i - 1] = gauss_weights[2 * i] = is_gauss(i) ? wg[i / 2] : 0.0;
    }
  }
  static const KronrodRule& instance() {
    static const KronrodRule rule;
    return rule;
  }
};

// One panel from its kronrod_points samples at lower + (upper - lower)(1 + node)/2.
inline Panel kronrod_panel(double lower, double upper, const Sample* samples) {
  const KronrodRule& rule = KronrodRule::instance();
  const double half = 0.5 * (upper - lower);
  double kronrod = 0, gauss = 0, inner = 0;
  for (std::size_t i = 0; i < KronrodRule::size; ++i) {
    kronrod += rule.kronrod_weights[i] * samples[i].value;
    gauss += rule.gauss_weights[i] * samples[i].value;
    inner += rule.kronrod_weights[i] * samples[i].error;
  }
  // The error is |K21 - G10| itself, not QUADPACK's smaller rescaling of it: a feature that
  // both rules under-sample (a transition's tail at a panel end) slips under the rescaled one.
  const double error = std::abs(kronrod - gauss);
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
  constexpr long K = detail::KronrodRule::size;  // nodes per panel
  while (true) {
    // All nodes of all new panels are evaluated together, so threads share the work evenly.
    const auto& nodes = detail::KronrodRule::instance().nodes;
    const long count = static_cast<long>(pending.size());
    std::vector<Sample> samples(static_cast<std::size_t>(count) * K);
    const long total = count * K;
#pragma omp parallel for schedule(dynamic, 4) if (options.parallel && total > K)
    for (long n = 0; n < total; ++n) {
      const auto& panel = pending[n / K];
      const double half = 0.5 * (panel.second - panel.first);
      samples[n] = f(panel.first + half * (1.0 + nodes[n % K]));
    }
    std::vector<detail::Panel> fresh(pending.size());
    for (long i = 0; i < count; ++i)
      fresh[i] = detail::kronrod_panel(pending[i].first, pending[i].second, &samples[i * K]);
    result.evaluations += count * K;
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
    const double target =
        std::max(options.relative_tolerance * std::abs(value), options.absolute_tolerance);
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
    if (pending.empty() || static_cast<long>(kept.size() + pending.size()) > options.max_panels)
      return result;  // not converged: error and value stand as the best available
    panels.swap(kept);
  }
}

}  // namespace modjscc::quadrature
