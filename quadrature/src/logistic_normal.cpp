#include "modjscc/quadrature/logistic_normal.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::quadrature {
namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double small_reach = 24.0, cached_reach = 100.0;  // |rho| the cached steps serve
constexpr double margin = 32.0;  // nats of accuracy: absolute error ~1e-14

// The trapezoidal sum h [f(0)/2 + sum_m f(m h)] of f(w) = sech(pi w) cos(w rho) exp(-g^2 w^2/2).
// The aliasing error is ~exp(-2 pi b/h) |f| on Im w = b = 0.45, where |cos(w rho)| grows like
// exp(b |rho|) and the Gaussian like exp(g^2 b^2/2): h keeps it `margin` nats below 1. The step is
// that of g rounded up to a quarter power of two (one step per bucket, so h sech(pi m h) is a
// table), and exp(-g^2 w_m^2/2) follows a two-multiplication recurrence: the result is a pure
// function of (rho, g), whatever was asked before.
class FourierSum {
 public:
  FourierSum(double g, double rho_reach) : g_(g) {
    constexpr double b = 0.45;
    const double bucket = std::exp2(std::ceil(4.0 * std::log2(g)) / 4.0);
    step_ = 2 * pi * b / (margin + b * rho_reach + 0.5 * b * b * bucket * bucket);
    const double reach = std::sqrt(2.0 * margin) / g;  // exp(-g^2 w^2/2) < e^-margin beyond
    count_ = static_cast<std::size_t>(std::ceil(reach / step_)) + 1;
  }

  double operator()(double rho, const std::vector<double>& sech_table) const {
    // Gaussian factors q^(m^2), q = exp(-g^2 h^2/2), by ratios q^(2m+1).
    const double q = std::exp(-0.5 * g_ * g_ * step_ * step_), q2 = q * q;
    thread_local std::vector<double> weights;
    weights.resize(count_);
    double gaussian = 1.0, ratio = q;
    for (std::size_t m = 0; m < count_; ++m) {
      weights[m] = sech_table[m] * gaussian;
      gaussian *= ratio;
      ratio *= q2;
    }
    weights[0] *= 0.5;
    // sum_m weights_m cos(m h rho) by Clenshaw's recurrence: one cosine.
    const double x = std::cos(step_ * rho);
    double next = 0, after = 0;  // b_{m+1}, b_{m+2}
    for (std::size_t m = count_ - 1; m >= 1; --m) {
      const double current = weights[m] + 2 * x * next - after;
      after = next;
      next = current;
    }
    return std::max(0.0, weights[0] + x * next - after);  // >= 0; rounding can dip below
  }

  double step() const { return step_; }
  std::size_t count() const { return count_; }

 private:
  double g_, step_;
  std::size_t count_;
};

// h sech(pi m h), m < count, for one step.
std::vector<double> sech_table(double step, std::size_t count) {
  std::vector<double> table(count);
  for (std::size_t m = 0; m < count; ++m)
    table[m] = step / std::cosh(pi * step * static_cast<double>(m));
  return table;
}

}  // namespace

double half_sech_mean(double rho, double g) {
  require_finite("rho", rho);
  if (!(g >= 4.0) || !std::isfinite(g)) throw invalid_parameter("g", g, "[4, inf)");
  rho = std::abs(rho);  // even in rho
  // Small |rho| (the common case) allows a coarser step: two cached reaches, exact beyond.
  const double reach = rho <= small_reach ? small_reach : rho <= cached_reach ? cached_reach : rho;
  const FourierSum sum(g, reach);
  if (reach > cached_reach) return sum(rho, sech_table(sum.step(), sum.count()));
  // Tables of the steps asked last on this thread, long enough (values depend only on step).
  struct Table {
    double step = -1;
    std::vector<double> values;
  };
  thread_local Table tables[4];
  Table& table = tables[static_cast<std::size_t>(sum.step() * 1e6) % 4];
  if (table.step != sum.step() || table.values.size() < sum.count()) {
    table.values = sech_table(sum.step(), std::max(sum.count(), table.values.size()));
    table.step = sum.step();
  }
  return sum(rho, table.values);
}

}  // namespace modjscc::quadrature
