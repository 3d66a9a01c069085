#pragma once
// A fixed 8-point Gauss-Legendre rule on each panel between `points`: the cheap first pass of
// both SDR engines, which only needs the distortion's scale.

#include <cstddef>
#include <vector>

#include "modjscc/quadrature/gauss_rules.hpp"

namespace modjscc::quadrature::detail {

/// The sum over panels of the rule applied to f(x).value; nodes evaluated in parallel when
/// asked and summed in a fixed order (the same result for any thread count).
template <class F>
double integrate_fixed(const F& f, const std::vector<double>& points, bool parallel) {
  const GaussRule& rule = gauss_legendre(8);
  const std::size_t per_panel = rule.nodes.size(), panels = points.size() - 1;
  std::vector<double> values(panels * per_panel);
  const auto total = static_cast<long>(values.size());
#pragma omp parallel for schedule(dynamic, 4) if (parallel && total > 16)
  for (long k = 0; k < total; ++k) {
    const auto panel = static_cast<std::size_t>(k) / per_panel;
    const auto node = static_cast<std::size_t>(k) % per_panel;
    const double half = 0.5 * (points[panel + 1] - points[panel]);
    values[k] =
        rule.weights[node] * half * f(points[panel] + half * (1.0 + rule.nodes[node])).value;
  }
  double sum = 0;
  for (double v : values) sum += v;
  return sum;
}

}  // namespace modjscc::quadrature::detail
