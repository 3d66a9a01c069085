// Gauss-Legendre and Gauss-Hermite rules (quadrature/gauss_rules.hpp): exactness on the
// polynomial degrees they promise, and demonstrably not one degree more.

#include <gtest/gtest.h>

#include <boost/math/special_functions/gamma.hpp>
#include <boost/math/special_functions/hermite.hpp>
#include <boost/math/special_functions/legendre.hpp>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/quadrature/gauss_rules.hpp"

namespace {

using modjscc::quadrature::gauss_hermite;
using modjscc::quadrature::gauss_legendre;
using modjscc::quadrature::GaussRule;

const double pi = 3.14159265358979323846;
const std::vector<int> orders = {1, 2, 3, 5, 8, 20, 50, 100};

// sum_i w_i x_i^k, with the sum of |terms| for a scale-aware tolerance.
std::pair<double, double> apply_monomial(const GaussRule& rule, int k) {
  double sum = 0, magnitude = 0;
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
    const double term = rule.weights[i] * std::pow(rule.nodes[i], k);
    sum += term;
    magnitude += std::abs(term);
  }
  return {sum, magnitude};
}

void check_structure(const GaussRule& rule, int n) {
  ASSERT_EQ(static_cast<int>(rule.nodes.size()), n);
  ASSERT_EQ(static_cast<int>(rule.weights.size()), n);
  for (int i = 0; i < n; ++i) {
    // Positive; for n = 400 the outermost weights (about e^-760) underflow to zero.
    if (n <= 200) {
      EXPECT_GT(rule.weights[i], 0.0) << "n = " << n << ", i = " << i;
    } else {
      EXPECT_GE(rule.weights[i], 0.0) << "n = " << n << ", i = " << i;
    }
    if (i > 0) {
      EXPECT_LT(rule.nodes[i - 1], rule.nodes[i]) << "n = " << n << ", i = " << i;
    }
    // The rules are symmetric about 0.
    EXPECT_NEAR(rule.nodes[i], -rule.nodes[n - 1 - i],
                1e-14 * std::max(1.0, std::abs(rule.nodes[i])));
    EXPECT_NEAR(rule.weights[i], rule.weights[n - 1 - i], 1e-13 * rule.weights[i]);
  }
}

TEST(GaussLegendre, StructureAndWeightSum) {
  for (int n : orders) {
    const GaussRule& rule = gauss_legendre(n);
    check_structure(rule, n);
    for (double x : rule.nodes) {
      EXPECT_GT(x, -1.0);
      EXPECT_LT(x, 1.0);
    }
    EXPECT_NEAR(std::accumulate(rule.weights.begin(), rule.weights.end(), 0.0), 2.0, 2e-15 * n)
        << "n = " << n;
  }
}

TEST(GaussLegendre, ExactForMonomialsUpToDegree2nMinus1) {
  for (int n : orders) {
    const GaussRule& rule = gauss_legendre(n);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      const double exact = k % 2 == 1 ? 0.0 : 2.0 / (k + 1);
      const auto [value, magnitude] = apply_monomial(rule, k);
      // High powers weigh the outermost nodes, whose weights 2/((1 - x^2) P_n'(x)^2) carry the
      // rounding of 1 - x^2 (relative 1e-13 at n = 100): an absolute 5e-16 on [-1, 1].
      EXPECT_NEAR(value, exact, 2e-14 * magnitude + 5e-16) << "n = " << n << ", k = " << k;
    }
  }
}

TEST(GaussLegendre, OrthogonalityOfLegendrePolynomials) {
  // sum_i w_i P_j(x_i) P_m(x_i) = delta_jm 2/(2j+1) whenever j + m <= 2n - 1.
  for (int n : {5, 20, 100}) {
    const GaussRule& rule = gauss_legendre(n);
    for (int j = 0; j < n; j += (n > 20 ? 7 : 1)) {
      for (int m = j; m + j <= 2 * n - 1 && m < n + 1; m += (n > 20 ? 5 : 1)) {
        double sum = 0;
        for (std::size_t i = 0; i < rule.nodes.size(); ++i)
          sum += rule.weights[i] * boost::math::legendre_p(j, rule.nodes[i]) *
                 boost::math::legendre_p(m, rule.nodes[i]);
        const double exact = j == m ? 2.0 / (2 * j + 1) : 0.0;
        EXPECT_NEAR(sum, exact, 1e-13) << "n = " << n << ", j = " << j << ", m = " << m;
      }
    }
  }
}

TEST(GaussLegendre, NotExactForDegree2n) {
  // The nodes are the roots of P_n, so the rule gives 0 for P_n^2 (degree 2n), whose
  // integral is 2/(2n+1).
  for (int n : orders) {
    const GaussRule& rule = gauss_legendre(n);
    double sum = 0;
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      const double p = boost::math::legendre_p(n, rule.nodes[i]);
      sum += rule.weights[i] * p * p;
    }
    EXPECT_NEAR(sum, 0.0, 1e-20) << "n = " << n;
    EXPECT_GT(2.0 / (2 * n + 1) - sum, 1e-3) << "n = " << n;
  }
  // And the monomial x^(2n) is off by the classical remainder
  // 2^(2n+1) (n!)^4 / ((2n+1) ((2n)!)^2) (for small n, where it exceeds rounding).
  for (int n : {1, 2, 3, 5, 8}) {
    const auto [value, magnitude] = apply_monomial(gauss_legendre(n), 2 * n);
    const double exact = 2.0 / (2 * n + 1);
    const double nf = std::tgamma(n + 1.0), n2f = std::tgamma(2.0 * n + 1.0);
    const double remainder = std::pow(2.0, 2 * n + 1) * std::pow(nf, 4) / ((2 * n + 1) * n2f * n2f);
    EXPECT_NEAR(exact - value, remainder, 1e-10 * remainder + 1e-15) << "n = " << n;
    EXPECT_GT(exact - value, 1e3 * 1e-16 * magnitude) << "n = " << n;
  }
}

TEST(GaussLegendre, IntegrateOnAnInterval) {
  // A degree-9 polynomial on [-0.5, 3] with 5 nodes: exact.
  auto p = [](double x) { return 1 - 2 * x + 3 * std::pow(x, 4) - 0.5 * std::pow(x, 9); };
  auto antiderivative = [](double x) {
    return x - x * x + 0.6 * std::pow(x, 5) - 0.05 * std::pow(x, 10);
  };
  const double exact = antiderivative(3.0) - antiderivative(-0.5);
  EXPECT_NEAR(modjscc::quadrature::integrate_gauss_legendre(p, -0.5, 3.0, 5), exact,
              1e-12 * std::abs(exact));
  // A smooth non-polynomial with enough nodes.
  EXPECT_NEAR(modjscc::quadrature::integrate_gauss_legendre([](double x) { return std::exp(x); },
                                                            0.0, 1.0, 12),
              std::expm1(1.0), 1e-15);
}

TEST(GaussHermite, StructureAndWeightSum) {
  for (int n : orders) {
    const GaussRule& rule = gauss_hermite(n);
    check_structure(rule, n);
    EXPECT_NEAR(std::accumulate(rule.weights.begin(), rule.weights.end(), 0.0), std::sqrt(pi),
                2e-15 * n)
        << "n = " << n;
  }
  check_structure(gauss_hermite(400), 400);
  const auto& big = gauss_hermite(400).weights;
  EXPECT_NEAR(std::accumulate(big.begin(), big.end(), 0.0), std::sqrt(pi), 1e-12);
}

TEST(GaussHermite, ExactForMomentsUpToDegree2nMinus1) {
  // integral x^k exp(-x^2) dx = Gamma((k+1)/2) for even k, 0 for odd k.
  for (int n : orders) {
    const GaussRule& rule = gauss_hermite(n);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      const double exact = k % 2 == 1 ? 0.0 : boost::math::tgamma((k + 1) / 2.0);
      const auto [value, magnitude] = apply_monomial(rule, k);
      EXPECT_NEAR(value, exact, 1e-12 * magnitude + 1e-300) << "n = " << n << ", k = " << k;
    }
  }
}

TEST(GaussHermite, OrthogonalityOfHermiteFunctions) {
  // sum_i w_i H_j H_m / sqrt(2^j j! 2^m m! pi) = delta_jm for j + m <= 2n - 1.
  for (int n : {5, 20, 100}) {
    const GaussRule& rule = gauss_hermite(n);
    auto norm = [](int j) {
      return std::exp(0.5 * (j * std::log(2.0) + std::lgamma(j + 1.0) + 0.5 * std::log(pi)));
    };
    for (int j = 0; j < n; j += (n > 20 ? 9 : 1)) {
      for (int m = j; m + j <= 2 * n - 1 && m < n + 1; m += (n > 20 ? 7 : 1)) {
        double sum = 0;
        for (std::size_t i = 0; i < rule.nodes.size(); ++i)
          sum += rule.weights[i] * boost::math::hermite(j, rule.nodes[i]) / norm(j) *
                 boost::math::hermite(m, rule.nodes[i]) / norm(m);
        EXPECT_NEAR(sum, j == m ? 1.0 : 0.0, 1e-11)
            << "n = " << n << ", j = " << j << ", m = " << m;
      }
    }
  }
}

TEST(GaussHermite, NotExactForDegree2n) {
  // The nodes are the roots of H_n: the rule gives 0 for H_n^2 exp(-x^2), whose integral is
  // 2^n n! sqrt(pi) > 0.
  for (int n : orders) {
    const GaussRule& rule = gauss_hermite(n);
    const double norm2 = std::exp(n * std::log(2.0) + std::lgamma(n + 1.0)) * std::sqrt(pi);
    double sum = 0;
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      const double h = boost::math::hermite(n, rule.nodes[i]);
      sum += rule.weights[i] * h * h;
    }
    EXPECT_LT(std::abs(sum) / norm2, 1e-12) << "n = " << n;
  }
  // The monomial x^(2n): the rule is off by n! sqrt(pi) / 2^n.
  for (int n : {1, 2, 3, 5, 8, 12}) {
    const auto [value, magnitude] = apply_monomial(gauss_hermite(n), 2 * n);
    const double exact = boost::math::tgamma(n + 0.5);
    const double remainder = std::tgamma(n + 1.0) * std::sqrt(pi) / std::pow(2.0, n);
    EXPECT_NEAR(exact - value, remainder, 1e-11 * exact) << "n = " << n;
  }
}

TEST(GaussRules, RejectOrdersOutOfRange) {
  EXPECT_THROW(gauss_legendre(0), modjscc::invalid_parameter);
  EXPECT_THROW(gauss_legendre(-3), std::invalid_argument);
  EXPECT_THROW(gauss_hermite(0), modjscc::invalid_parameter);
  EXPECT_THROW(gauss_hermite(401), modjscc::invalid_parameter);
  // Cached: the same object comes back.
  EXPECT_EQ(&gauss_legendre(7), &gauss_legendre(7));
  EXPECT_EQ(&gauss_hermite(9), &gauss_hermite(9));
}

}  // namespace
