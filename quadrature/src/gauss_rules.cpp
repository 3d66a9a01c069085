#include "modjscc/quadrature/gauss_rules.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <map>
#include <mutex>

#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::quadrature {
namespace {

constexpr double pi = 3.14159265358979323846;

// Legendre P_n(x) and its derivative by the three-term recurrence.
void legendre(int n, double x, double& value, double& derivative) {
  double p0 = 1.0, p1 = x;
  for (int k = 2; k <= n; ++k) {
    const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  value = n == 0 ? 1.0 : p1;
  derivative = n * (x * p1 - p0) / (x * x - 1.0);
}

GaussRule make_legendre(int n) {
  GaussRule rule{std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < (n + 1) / 2; ++i) {
    // Tricomi's initial guess, then Newton to full precision.
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    double value = 0, derivative = 1;
    for (int iteration = 0; iteration < 100; ++iteration) {
      legendre(n, x, value, derivative);
      const double step = value / derivative;
      x -= step;
      if (std::abs(step) < 1e-17) break;
    }
    legendre(n, x, value, derivative);
    const double weight = 2.0 / ((1.0 - x * x) * derivative * derivative);
    rule.nodes[i] = -x;
    rule.nodes[n - 1 - i] = x;
    rule.weights[i] = rule.weights[n - 1 - i] = weight;
  }
  if (n % 2 == 1) rule.nodes[n / 2] = 0.0;
  return rule;
}

// Orthonormal Hermite functions h_n(x) = H_n(x) exp(-x^2/2)/sqrt(2^n n! sqrt(pi)); the scaled
// form keeps the recurrence in range for large n and |x|.
void hermite_function(int n, double x, double& value, double& previous) {
  double h0 = std::pow(pi, -0.25) * std::exp(-0.5 * x * x), h1 = std::sqrt(2.0) * x * h0;
  if (n == 0) {
    value = h0;
    previous = 0;
    return;
  }
  for (int k = 2; k <= n; ++k) {
    const double h2 = std::sqrt(2.0 / k) * x * h1 - std::sqrt((k - 1.0) / k) * h0;
    h0 = h1;
    h1 = h2;
  }
  value = h1;
  previous = h0;
}

GaussRule make_hermite(int n) {
  // Golub–Welsch: the Jacobi matrix of the Hermite weight has off-diagonal sqrt(k/2).
  Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(n, n);
  for (int k = 1; k < n; ++k) jacobi(k, k - 1) = jacobi(k - 1, k) = std::sqrt(0.5 * k);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(jacobi);
  GaussRule rule{std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < n; ++i) {
    // Refine each node by Newton on h_n (h_n' = sqrt(2n) h_{n-1} - x h_n). The Christoffel
    // weight in Hermite-function form is w = exp(-x^2) / (n h_{n-1}(x)^2).
    double x = solver.eigenvalues()(i);
    double value = 0, previous = 0;
    for (int iteration = 0; iteration < 20; ++iteration) {
      hermite_function(n, x, value, previous);
      const double derivative = std::sqrt(2.0 * n) * previous - x * value;
      const double step = value / derivative;
      x -= step;
      if (std::abs(step) < 1e-16 * std::max(1.0, std::abs(x))) break;
    }
    hermite_function(n, x, value, previous);
    rule.nodes[i] = x;
    rule.weights[i] = std::exp(-x * x) / (n * previous * previous);
  }
  // Symmetrize: the rule is exactly symmetric; averaging removes rounding asymmetry.
  for (int i = 0; i < n / 2; ++i) {
    const double x = 0.5 * (rule.nodes[n - 1 - i] - rule.nodes[i]);
    const double w = 0.5 * (rule.weights[n - 1 - i] + rule.weights[i]);
    rule.nodes[i] = -x;
    rule.nodes[n - 1 - i] = x;
    rule.weights[i] = rule.weights[n - 1 - i] = w;
  }
  if (n % 2 == 1) rule.nodes[n / 2] = 0.0;
  return rule;
}

template <class Make>
const GaussRule& cached(std::map<int, GaussRule>& cache, std::mutex& mutex, int n, Make make) {
  std::lock_guard<std::mutex> lock(mutex);
  auto found = cache.find(n);
  if (found == cache.end()) found = cache.emplace(n, make(n)).first;
  return found->second;
}

}  // namespace

const GaussRule& gauss_legendre(int n) {
  if (n < 1 || n > 100000) throw invalid_parameter("n", n, "[1, 100000]");
  static std::map<int, GaussRule> cache;
  static std::mutex mutex;
  return cached(cache, mutex, n, make_legendre);
}

const GaussRule& gauss_hermite(int n) {
  if (n < 1 || n > 400) throw invalid_parameter("n", n, "[1, 400]");
  static std::map<int, GaussRule> cache;
  static std::mutex mutex;
  return cached(cache, mutex, n, make_hermite);
}

}  // namespace modjscc::quadrature
