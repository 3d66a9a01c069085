#pragma once
/// \file
/// Gauss–Legendre and Gauss–Hermite rules of any order, computed once and cached.
/// (Boost 1.74 has Gauss–Legendre only for a few fixed orders and no Gauss–Hermite.)

#include <vector>

namespace modjscc::quadrature {

/// Nodes and weights of an n-point rule, nodes ascending.
struct GaussRule {
  std::vector<double> nodes;
  std::vector<double> weights;
};

/// n-point Gauss–Legendre rule on [-1, 1] (Newton on the three-term recurrence); exact for
/// polynomials of degree <= 2n - 1. n >= 1. Thread-safe; the reference stays valid.
const GaussRule& gauss_legendre(int n);

/// n-point Gauss–Hermite rule for the weight exp(-x^2) on the real line (Golub–Welsch on the
/// Jacobi matrix, nodes refined by Newton); exact for p(x) exp(-x^2) with deg p <= 2n - 1.
/// n in [1, 400]. Thread-safe; the reference stays valid.
const GaussRule& gauss_hermite(int n);

/// The integral of f over [a, b] with the n-point Gauss–Legendre rule.
template <class F>
double integrate_gauss_legendre(const F& f, double a, double b, int n) {
  const GaussRule& rule = gauss_legendre(n);
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0.0;
  for (std::size_t i = 0; i < rule.nodes.size(); ++i)
    sum += rule.weights[i] * f(mid + half * rule.nodes[i]);
  return half * sum;
}

}  // namespace modjscc::quadrature
