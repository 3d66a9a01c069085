#pragma once
// An independent evaluation of a piecewise-affine encoder's distortion: Boost's recursive
// adaptive Gauss-Kronrod over y and then b, with the per-sample posterior. It shares nothing
// with the engine's integration but the posterior itself (checked on its own against
// independent integrals), and is slow: for tests.

#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <vector>

#include "modjscc/core/piecewise_affine.hpp"
#include "modjscc/quadrature/piecewise_posterior.hpp"

namespace modjscc::test {

// Integral of g over [lower, upper] (ends possibly infinite) by recursive adaptive G15/K31.
template <class G>
double integral(const G& g, double lower, double upper, double tolerance = 1e-13,
                unsigned depth = 15) {
  using Rule = boost::math::quadrature::gauss_kronrod<double, 31>;
  return Rule::integrate(g, lower, upper, depth, tolerance);
}

// D by Boost's recursive adaptive Gauss-Kronrod over y and then b (finite ranges that hold all
// but e^-70 of the mass, the b-range split at the images of every piece), with the posterior
// variance from the per-sample decoder (checked against its own independent integrals in
// test_piecewise_affine): an integration independent of the engine's.
inline double reference_distortion(const PiecewiseAffineEncoder& map, double s2, double sigma2) {
  const quadrature::PiecewisePosterior posterior(map);
  quadrature::DecoderSetting setting;
  setting.pz = s2;
  setting.snr = 1 / sigma2;
  double b_low = 0, b_high = 0;
  std::vector<double> b_points;
  for (const AffinePiece& p : map.pieces())
    for (double x : {std::max(p.lower, -12.0), std::min(p.upper, 12.0)}) {
      const double b = p.offset + p.slope * x;
      b_points.push_back(b);
      b_low = std::min(b_low, b - 13 * std::sqrt(sigma2));
      b_high = std::max(b_high, b + 13 * std::sqrt(sigma2));
    }
  b_points.push_back(b_low);
  b_points.push_back(b_high);
  std::sort(b_points.begin(), b_points.end());
  const double y_reach = 12 * std::sqrt(1 + s2);
  auto over_b = [&](double y) {
    double sum = 0;
    for (std::size_t i = 0; i + 1 < b_points.size(); ++i) {
      if (!(b_points[i + 1] > b_points[i])) continue;
      sum += integral(
          [&](double b) {
            const auto m = posterior.moments(setting, b, y);
            return std::exp(m.log_evidence) * m.variance;
          },
          b_points[i], b_points[i + 1], 1e-12, 10);
    }
    return sum;
  };
  double total = 0;
  for (int panel = 0; panel < 16; ++panel)
    total +=
        integral(over_b, y_reach * (panel / 8.0 - 1), y_reach * ((panel + 1) / 8.0 - 1), 1e-11, 8);
  return total;
}

// The same D by a product rule: 30-point Gauss-Legendre on equal panels no wider than
// `width` times the posterior's sd in y (given y alone) and the channel's sd in b, over
// 12 sd of Y and the map's range on |x| <= 9 widened by 11 channel sd. The integrand is
// analytic in (b, y) (each piece's share is a truncated Gaussian whose moments are analytic in
// b), so the rule converges fast; halving `width` shows by how much. Much faster than
// reference_distortion on maps of many pieces.
inline double reference_distortion_product(const PiecewiseAffineEncoder& map, double s2,
                                           double sigma2, double width = 1.0) {
  using Rule = boost::math::quadrature::gauss<double, 30>;
  const quadrature::PiecewisePosterior posterior(map);
  quadrature::DecoderSetting setting;
  setting.pz = s2;
  setting.snr = 1 / sigma2;
  const double sigma = std::sqrt(sigma2), sd_post = std::sqrt(s2 / (1 + s2));
  double b_low = 0, b_high = 0;
  for (const AffinePiece& p : map.pieces())
    for (double x : {std::max(p.lower, -9.0), std::min(p.upper, 9.0)})
      if (x >= p.lower && x <= p.upper) {
        b_low = std::min(b_low, p.offset + p.slope * x - 11 * sigma);
        b_high = std::max(b_high, p.offset + p.slope * x + 11 * sigma);
      }
  const double y_reach = 12 * std::sqrt(1 + s2);
  const int b_panels = static_cast<int>(std::ceil((b_high - b_low) / (width * sigma)));
  const int y_panels = static_cast<int>(std::ceil(2 * y_reach / (width * sd_post)));
  auto panels = [](auto f, double from, double to, int count) {
    double sum = 0;
    for (int k = 0; k < count; ++k)
      sum +=
          Rule::integrate(f, from + (to - from) * k / count, from + (to - from) * (k + 1) / count);
    return sum;
  };
  return panels(
      [&](double y) {
        return panels(
            [&](double b) {
              const auto m = posterior.moments(setting, b, y);
              return std::exp(m.log_evidence) * m.variance;
            },
            b_low, b_high, b_panels);
      },
      -y_reach, y_reach, y_panels);
}

}  // namespace modjscc::test
