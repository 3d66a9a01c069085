// half_sech_mean against direct adaptive integration (boost's Gauss-Kronrod), and the
// two-cell identity it stands for.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/quadrature/logistic_normal.hpp"

namespace {

using modjscc::quadrature::half_sech_mean;

// E[sech((g Z - rho)/2)]/2 over panels split where the sech peaks (z = rho/g).
double direct(double rho, double g) {
  auto f = [&](double z) {
    return std::exp(-0.5 * z * z) / std::sqrt(2 * M_PI) * 0.5 / std::cosh(0.5 * (g * z - rho));
  };
  const double peak = rho / g;
  double points[] = {-40, peak - 60 / g, peak - 5 / g, peak, peak + 5 / g, peak + 60 / g, 40};
  std::sort(std::begin(points), std::end(points));
  double sum = 0;
  for (int i = 0; i < 6; ++i)
    sum += boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, points[i],
                                                                         points[i + 1], 10, 1e-15);
  return sum;
}

TEST(HalfSechMean, MatchesDirectIntegrationToAbsolute1e15) {
  for (double g : {4.0, 6.0, 8.8, 15.0, 30.0, 100.0})
    for (double rho : {0.0, 0.7, -5.0, 20.0, 45.0, -90.0, 99.0, 101.0, 400.0})
      EXPECT_NEAR(half_sech_mean(rho, g), direct(std::abs(rho), g), 2e-15)
          << "g " << g << ", rho " << rho;
}

TEST(HalfSechMean, IsTheMassTwoSeparatedGaussiansShare) {
  // integral p_i p_j / (p_i + p_j) dd for p = a N(d; c, S), by direct integration.
  const double a_i = 0.7, a_j = 0.002, c_i = -1.3, c_j = 2.1, spread = 0.2;
  const double g = (c_j - c_i) / std::sqrt(spread), rho = std::log(a_i / a_j);
  auto p = [&](double a, double c, double d) {
    return a * std::exp(-0.5 * (d - c) * (d - c) / spread) / std::sqrt(2 * M_PI * spread);
  };
  auto shared = [&](double d) {
    const double pi = p(a_i, c_i, d), pj = p(a_j, c_j, d);
    return pi + pj > 0 ? pi * pj / (pi + pj) : 0.0;
  };
  const double value =
      boost::math::quadrature::gauss_kronrod<double, 61>::integrate(shared, -20, 20, 20, 1e-14);
  EXPECT_NEAR(std::sqrt(a_i * a_j) * std::exp(-g * g / 8) * half_sech_mean(rho, g), value,
              1e-13 * value);
}

TEST(HalfSechMean, RefusesSmallOrNonFiniteArguments) {
  EXPECT_THROW(half_sech_mean(0.0, 3.9), modjscc::invalid_parameter);
  EXPECT_THROW(half_sech_mean(NAN, 8.0), modjscc::invalid_parameter);
  EXPECT_THROW(half_sech_mean(1.0, INFINITY), modjscc::invalid_parameter);
}

}  // namespace
