#pragma once
/// \file
/// Test-side quadrature, independent of the library's own integrators: globally adaptive
/// integration over breakpoints with boost's Gauss-Kronrod 31-point rule as the panel rule.

#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

namespace modjscc::test {

// Panels are refined globally, QUADPACK-style (QAG): the panel with the largest error estimate is
// bisected until the summed estimate meets max(relative * |total|, absolute). The rule is
// boost's 31-point Gauss-Kronrod pair. (Boost's own recursive integrate() judges each piece
// relative to itself, over-refining negligible tails, and in Boost 1.74 the error it reports
// is not scaled by the half-width of the interval.)
struct Integral {
  double value = 0, error = 0;
  long panels = 0;
  bool converged = false;
};

template <class F>
Integral integrate_global(const F& f, std::vector<double> points, double relative_tolerance,
                          double absolute_tolerance = 0.0, long max_panels = 50000) {
  using GK = boost::math::quadrature::gauss_kronrod<double, 31>;
  struct Panel {
    double lower, upper, value, error;
    bool operator<(const Panel& other) const { return error < other.error; }
  };
  // One 31-point Kronrod panel with its embedded 15-point Gauss rule (boost's tables), and
  // QUADPACK's error estimate: |K - G| scaled by min(1, (200 |K - G| / resasc)^1.5), where resasc
  // is the integral of |f - mean f|, with the floor 50 eps resabs.
  auto panel = [&f](double lower, double upper) {
    using Gauss = boost::math::quadrature::gauss<double, 15>;
    const auto& x = GK::abscissa();  // x[0] = 0; the Gauss nodes are x[0], x[2], x[4], ...
    const auto& wk = GK::weights();
    const auto& wg = Gauss::weights();
    const double half = 0.5 * (upper - lower), mid = 0.5 * (upper + lower);
    double values[2][16];
    const double centre = f(mid);
    double kronrod = wk[0] * centre, gauss = wg[0] * centre, resabs = wk[0] * std::abs(centre);
    for (std::size_t i = 1; i < x.size(); ++i) {
      values[0][i] = f(mid - half * x[i]);
      values[1][i] = f(mid + half * x[i]);
      kronrod += wk[i] * (values[0][i] + values[1][i]);
      resabs += wk[i] * (std::abs(values[0][i]) + std::abs(values[1][i]));
      if (i % 2 == 0) gauss += wg[i / 2] * (values[0][i] + values[1][i]);
    }
    const double mean = 0.5 * kronrod;
    double resasc = wk[0] * std::abs(centre - mean);
    for (std::size_t i = 1; i < x.size(); ++i)
      resasc += wk[i] * (std::abs(values[0][i] - mean) + std::abs(values[1][i] - mean));
    double error = std::abs((kronrod - gauss) * half);
    resasc *= std::abs(half);
    resabs *= std::abs(half);
    if (resasc != 0 && error != 0)
      error = resasc * std::min(1.0, std::pow(200.0 * error / resasc, 1.5));
    if (resabs > std::numeric_limits<double>::min() / (50 * std::numeric_limits<double>::epsilon()))
      error = std::max(50 * std::numeric_limits<double>::epsilon() * resabs, error);
    return Panel{lower, upper, half * kronrod, error};
  };
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  std::priority_queue<Panel> queue;
  double total = 0, error = 0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Panel p = panel(points[i], points[i + 1]);
    total += p.value;
    error += p.error;
    queue.push(p);
  }
  auto target = [&] { return std::max(relative_tolerance * std::abs(total), absolute_tolerance); };
  long panels = static_cast<long>(queue.size());
  while (!queue.empty() && error > target() && panels < max_panels) {
    const Panel worst = queue.top();
    const double mid = 0.5 * (worst.lower + worst.upper);
    if (!(worst.lower < mid && mid < worst.upper)) break;
    queue.pop();
    const Panel left = panel(worst.lower, mid), right = panel(mid, worst.upper);
    total += left.value + right.value - worst.value;
    error += left.error + right.error - worst.error;
    queue.push(left);
    queue.push(right);
    ++panels;
  }
  // Sum again in a fixed order: the running sums drift by rounding.
  std::vector<Panel> all;
  all.reserve(queue.size());
  while (!queue.empty()) {
    all.push_back(queue.top());
    queue.pop();
  }
  std::sort(all.begin(), all.end(),
            [](const Panel& a, const Panel& b) { return a.lower < b.lower; });
  Integral result;
  for (const auto& p : all) {
    result.value += p.value;
    result.error += p.error;
  }
  result.panels = panels;
  result.converged =
      result.error <= std::max(relative_tolerance * std::abs(result.value), absolute_tolerance);
  return result;
}

// Keeps the first of every run of points closer than `gap`, and both ends.
inline std::vector<double> thinned(std::vector<double> points, double gap) {
  std::sort(points.begin(), points.end());
  std::vector<double> kept;
  for (double p : points)
    if (kept.empty() || p - kept.back() >= gap) kept.push_back(p);
  if (!points.empty() && kept.back() != points.back()) {
    if (kept.size() > 1 && points.back() - kept.back() < gap)
      kept.back() = points.back();
    else
      kept.push_back(points.back());
  }
  return kept;
}

}  // namespace modjscc::test
