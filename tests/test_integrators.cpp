// The public integrators on their own: integrate_adaptive (adaptive.hpp) and the trapezoidal
// rules integrate_trapezoid and integrate_sinh_trapezoid (trapezoid.hpp), against closed-form
// integrals. Each is checked for its value, for convergence as the nodes double, for an error
// estimate that bounds the true error, and for the inputs its header documents as special.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "modjscc/quadrature/adaptive.hpp"
#include "modjscc/quadrature/trapezoid.hpp"

namespace {

using modjscc::quadrature::AdaptiveOptions;
using modjscc::quadrature::AdaptiveResult;
using modjscc::quadrature::integrate_adaptive;
using modjscc::quadrature::integrate_sinh_trapezoid;
using modjscc::quadrature::integrate_trapezoid;
using modjscc::quadrature::Sample;
using modjscc::quadrature::TrapezoidOptions;

const double pi = 3.14159265358979323846;
const double sqrt_pi = std::sqrt(pi);
constexpr double eps = std::numeric_limits<double>::epsilon();
// Relative rounding of a sum of a few hundred terms: below it, no rule can be judged.
constexpr double rounding_floor = 32 * eps;

/// A test integral: the integrand, its range, its value in closed form, and where its bump is
/// and how wide (for the sinh rule).
struct Case {
  std::string name;
  std::function<double(double)> f;
  double lower, upper;
  double exact;
  double centre = 0.0, width = 1.0;
};

// Smooth and negligible at both ends of the range (e^-81 at |x| = 9), as the trapezoidal rules
// require; their truncation to the range is far below any tolerance asked here.
std::vector<Case> decaying_cases() {
  return {
      {"exp(-x^2)", [](double x) { return std::exp(-x * x); }, -9, 9, sqrt_pi},
      {"x^4 exp(-x^2)", [](double x) { return std::pow(x, 4) * std::exp(-x * x); }, -9, 9,
       0.75 * sqrt_pi},
      {"exp(-x^2) cos(3x)", [](double x) { return std::exp(-x * x) * std::cos(3 * x); }, -9, 9,
       sqrt_pi * std::exp(-2.25)},
      {"exp(-(x-1)^2/0.02)", [](double x) { return std::exp(-(x - 1) * (x - 1) / 0.02); }, -1.5,
       2.5, std::sqrt(0.02 * pi), 1.0, 0.1},
      {"sech(x)", [](double x) { return 1 / std::cosh(x); }, -45, 45, pi},
  };
}

// |value - exact| <= error, but for the rounding of the sum (a few ulps per node).
void expect_error_bounds_truth(const AdaptiveResult& r, const Case& c, const std::string& what) {
  const double rounding = 10 * eps * std::abs(c.exact) * std::sqrt(double(r.evaluations));
  EXPECT_LE(std::abs(r.value - c.exact), r.error + rounding)
      << what << ": value " << r.value << ", error estimate " << r.error;
}

// For each case and tolerance: converged, an estimate within the tolerance, and one that
// bounds the true error. `integrate(c, relative)` is the rule under test.
template <class Integrate>
void expect_requested_accuracy(const std::vector<Case>& cases, const Integrate& integrate) {
  for (const Case& c : cases)
    for (double relative : {1e-4, 1e-8, 1e-12}) {
      const AdaptiveResult r = integrate(c, relative);
      const std::string what = c.name + " at " + std::to_string(relative);
      EXPECT_TRUE(r.converged) << what;
      EXPECT_LE(r.error, relative * std::abs(r.value)) << what;
      expect_error_bounds_truth(r, c, what);
    }
}

// integrate_trapezoid wants the integrand a whole grid at a time.
auto grid_of(const std::function<double(double)>& f) {
  return [f](double first, double step, long count, double* values) {
    for (long k = 0; k < count; ++k) values[k] = f(first + static_cast<double>(k) * step);
  };
}

// ---------------------------------------------------------------------------------------------
// integrate_adaptive

Sample exact_sample(const std::function<double(double)>& f, double x) {
  return {f(x), 0.0};
}

AdaptiveResult adaptive(const Case& c, double relative, std::vector<double> breakpoints = {}) {
  if (breakpoints.empty()) breakpoints = {c.lower, c.upper};
  AdaptiveOptions options;
  options.relative_tolerance = relative;
  return integrate_adaptive([&](double x) { return exact_sample(c.f, x); }, breakpoints, options);
}

TEST(IntegrateAdaptive, PolynomialsUpToDegree19AreExactOnOnePanel) {
  // G10 is exact to degree 19 and K21 beyond: the two agree to rounding, so no panel is split.
  for (int degree : {0, 1, 5, 12, 19}) {
    const Case c{"x^" + std::to_string(degree), [degree](double x) { return std::pow(x, degree); },
                 -0.5, 2.0,
                 (std::pow(2.0, degree + 1) - std::pow(-0.5, degree + 1)) / (degree + 1)};
    const AdaptiveResult r = adaptive(c, 1e-13);
    EXPECT_TRUE(r.converged) << c.name;
    EXPECT_EQ(r.panels, 1) << c.name;
    EXPECT_EQ(r.evaluations, 21) << c.name;
    EXPECT_NEAR(r.value, c.exact, 1e-14 * std::abs(c.exact)) << c.name;
  }
}

TEST(IntegrateAdaptive, DegreeBeyondTheGaussRuleIsSplitUntilTheTolerance) {
  // x^40 on [0, 1]: G10 is off, so the first panel's estimate is large and panels are halved.
  const Case c{"x^40", [](double x) { return std::pow(x, 40); }, 0, 1, 1.0 / 41};
  const AdaptiveResult r = adaptive(c, 1e-12);
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.panels, 1);
  EXPECT_LE(r.error, 1e-12 * r.value);
  expect_error_bounds_truth(r, c, c.name);
}

TEST(IntegrateAdaptive, ClosedFormsToTheRequestedAccuracy) {
  std::vector<Case> cases = decaying_cases();
  cases.push_back(
      {"1/(1+25x^2)", [](double x) { return 1 / (1 + 25 * x * x); }, -1, 1, 0.4 * std::atan(5.0)});
  cases.push_back({"sqrt(x)", [](double x) { return std::sqrt(x); }, 0, 1, 2.0 / 3});
  cases.push_back({"log(x)", [](double x) { return std::log(x); }, 0, 1, -1.0});
  expect_requested_accuracy(cases,
                            [](const Case& c, double relative) { return adaptive(c, relative); });
}

TEST(IntegrateAdaptive, TighterTolerancesGiveSmallerErrors) {
  const Case c{"sqrt(x)", [](double x) { return std::sqrt(x); }, 0, 1, 2.0 / 3};
  double previous = std::numeric_limits<double>::infinity();
  long evaluations = 0;
  for (double relative : {1e-3, 1e-6, 1e-9, 1e-12}) {
    const AdaptiveResult r = adaptive(c, relative);
    const double error = std::abs(r.value - c.exact);
    EXPECT_LE(error, relative * c.exact) << relative;
    EXPECT_LT(error, previous) << relative;
    EXPECT_GT(r.evaluations, evaluations) << relative;
    previous = error;
    evaluations = r.evaluations;
  }
}

TEST(IntegrateAdaptive, CarriesTheIntegratedInnerError) {
  // An integrand whose every sample claims an error of 1e-6: the result claims its integral.
  AdaptiveOptions options;
  options.relative_tolerance = 1e-3;
  const AdaptiveResult r = integrate_adaptive(
      [](double x) {
        return Sample{std::exp(x), 1e-6};
      },
      std::vector<double>{0.0, 2.0}, options);
  EXPECT_NEAR(r.value, std::expm1(2.0), 1e-13);
  EXPECT_GE(r.error, 2e-6 * (1 - 1e-12));
  EXPECT_LE(r.error, 2e-6 * (1 + 1e-6));
}

TEST(IntegrateAdaptive, BreakpointsAreSortedAndDeduplicated) {
  const Case c = decaying_cases()[2];
  const AdaptiveResult sorted = adaptive(c, 1e-10, {c.lower, -1.0, 0.0, 2.0, c.upper});
  const AdaptiveResult shuffled =
      adaptive(c, 1e-10, {2.0, c.upper, 0.0, c.lower, -1.0, 2.0, c.lower, 0.0});
  EXPECT_EQ(std::memcmp(&sorted.value, &shuffled.value, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&sorted.error, &shuffled.error, sizeof(double)), 0);
  EXPECT_EQ(sorted.evaluations, shuffled.evaluations);
  EXPECT_EQ(sorted.panels, shuffled.panels);
}

TEST(IntegrateAdaptive, FewerThanTwoDistinctBreakpointsIntegrateToZero) {
  const Case c = decaying_cases()[0];
  for (const std::vector<double>& points :
       {std::vector<double>{}, std::vector<double>{1.0}, std::vector<double>{1.0, 1.0}}) {
    AdaptiveOptions options;
    const AdaptiveResult r =
        integrate_adaptive([&](double x) { return exact_sample(c.f, x); }, points, options);
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.value, 0.0);
    EXPECT_EQ(r.error, 0.0);
    EXPECT_EQ(r.evaluations, 0);
  }
}

TEST(IntegrateAdaptive, StopsAtMaxPanelsWithAnHonestEstimate) {
  // log(x) on [0, 1] needs many halvings towards 0 for 1e-14; 8 panels are not enough.
  const Case c{"log(x)", [](double x) { return std::log(x); }, 0, 1, -1.0};
  AdaptiveOptions options;
  options.relative_tolerance = 1e-14;
  options.max_panels = 8;
  const AdaptiveResult r = integrate_adaptive([&](double x) { return exact_sample(c.f, x); },
                                              std::vector<double>{0.0, 1.0}, options);
  EXPECT_FALSE(r.converged);
  EXPECT_LE(r.panels, options.max_panels);
  EXPECT_GT(r.error, options.relative_tolerance * std::abs(r.value));
  expect_error_bounds_truth(r, c, c.name);
}

TEST(IntegrateAdaptive, ParallelEvaluationGivesTheSameBytes) {
  const Case c = decaying_cases()[2];
  AdaptiveOptions serial, parallel;
  serial.relative_tolerance = parallel.relative_tolerance = 1e-13;
  parallel.parallel = true;
  auto f = [&](double x) { return exact_sample(c.f, x); };
  const std::vector<double> points{c.lower, -2.0, 0.5, c.upper};
  const AdaptiveResult a = integrate_adaptive(f, points, serial);
  const AdaptiveResult b = integrate_adaptive(f, points, parallel);
  EXPECT_EQ(std::memcmp(&a.value, &b.value, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&a.error, &b.error, sizeof(double)), 0);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

// ---------------------------------------------------------------------------------------------
// integrate_trapezoid

AdaptiveResult trapezoid(const Case& c, double coarsest_step, double relative,
                         int initial_level = 0) {
  TrapezoidOptions options;
  options.relative_tolerance = relative;
  options.initial_level = initial_level;
  return integrate_trapezoid(grid_of(c.f), c.lower, c.upper, coarsest_step, options);
}

TEST(IntegrateTrapezoid, ClosedFormsToTheRequestedAccuracy) {
  // The halving estimate only sees what the first grid resolves: its step is the bump's width
  // (a grid through the peak of a narrower bump would not change on halving).
  expect_requested_accuracy(decaying_cases(), [](const Case& c, double relative) {
    return trapezoid(c, c.width, relative);
  });
}

TEST(IntegrateTrapezoid, ConvergesGeometricallyForDecayingIntegrands) {
  // exp(-x^2) with step h is off by at most about 2 sqrt(pi) exp(-pi^2/h^2) (Poisson
  // summation): each halving of the step far more than squares the relative error, until
  // rounding.
  const Case c{"exp(-x^2)", [](double x) { return std::exp(-x * x); }, -8, 8, sqrt_pi};
  double previous = 1.0;
  for (int level = 1; level <= 4; ++level) {
    // Tolerance 1 accepts the first halving: the value is the rule at step h = 4 / 2^level.
    const AdaptiveResult r = trapezoid(c, 4.0, 1.0, level - 1);
    const double error = std::abs(r.value - c.exact) / c.exact;
    const double h = std::ldexp(4.0, -level);
    EXPECT_LE(error, std::max(2.5 * std::exp(-pi * pi / (h * h)), rounding_floor)) << "h " << h;
    EXPECT_LE(error, std::max(previous * previous, rounding_floor)) << "h " << h;
    previous = error;
  }
}

TEST(IntegrateTrapezoid, HalvingAddsTheMidpoints) {
  // x^2 on [0, 1] is not negligible at the ends: there the rule is only O(h^2), and exactly
  // T(h) = 1/3 + h^2/6 (Euler-Maclaurin). Tolerance 0 cannot be met: all 7 halvings run,
  // each adding the midpoints of the previous grid.
  const Case c{"x^2", [](double x) { return x * x; }, 0, 1, 1.0 / 3};
  for (int initial_level : {-1, 0, 2}) {
    const AdaptiveResult r = trapezoid(c, 0.25, 0.0, initial_level);
    const long intervals =
        std::max(2L, static_cast<long>(std::ceil(std::ldexp(4.0, initial_level))));
    const double h = 1.0 / static_cast<double>(intervals << 7);
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.panels, 7);
    EXPECT_EQ(r.evaluations, (intervals << 7) + 1);
    EXPECT_NEAR(r.value, c.exact + h * h / 6, 1e-14);
  }
}

TEST(IntegrateTrapezoid, EmptyRangeIntegratesToZero) {
  const Case c = decaying_cases()[0];
  TrapezoidOptions options;
  const AdaptiveResult r = integrate_trapezoid(grid_of(c.f), 0.5, 0.5, 0.1, options);
  EXPECT_EQ(r.value, 0.0);
  EXPECT_TRUE(r.converged);
}

// ---------------------------------------------------------------------------------------------
// integrate_sinh_trapezoid

AdaptiveResult sinh_rule(const Case& c, double relative, int initial_level = 0) {
  TrapezoidOptions options;
  options.relative_tolerance = relative;
  options.initial_level = initial_level;
  return integrate_sinh_trapezoid(c.f, c.centre, c.width, c.lower, c.upper, options);
}

// Beyond the decaying cases, the sinh map suits tails that a uniform grid would need a vast
// range for: algebraic ones (x = sinh(s) turns 1/(1+x^2)^4 into sech^7(s)), or exponential
// ones off the middle of the range.
std::vector<Case> sinh_cases() {
  std::vector<Case> cases = decaying_cases();
  cases.push_back(
      {"1/(1+x^2)^4", [](double x) { return std::pow(1 + x * x, -4); }, -1e4, 1e4, 5 * pi / 16});
  cases.push_back({"logistic density at 3, scale 2",
                   [](double x) { return 0.125 / std::pow(std::cosh(0.25 * (x - 3)), 2); }, -150,
                   200, 1.0, 3.0, 2.0});
  return cases;
}

TEST(IntegrateSinhTrapezoid, ClosedFormsToTheRequestedAccuracy) {
  expect_requested_accuracy(sinh_cases(),
                            [](const Case& c, double relative) { return sinh_rule(c, relative); });
}

TEST(IntegrateSinhTrapezoid, HalvingTheStepSquaresTheError) {
  // sech^7(s) is analytic in the strip |Im s| < pi/2: the error falls like exp(-c/h).
  const Case c = sinh_cases()[5];
  double previous = 1.0;
  for (int level = -1; level <= 4; ++level) {
    const AdaptiveResult r = sinh_rule(c, 1.0, level - 1);
    const double error = std::abs(r.value - c.exact) / c.exact;
    EXPECT_LE(error, std::max(previous * previous, rounding_floor)) << "level " << level;
    previous = error;
  }
  EXPECT_LE(previous, rounding_floor);
}

TEST(IntegrateSinhTrapezoid, UnreachableToleranceUsesEveryFinestNode) {
  // exp(-|x|) has a kink at the centre: there the rule is only O(h^2), off by exactly h^2/6 to
  // leading order (Euler-Maclaurin on each side of the kink, where the mapped integrand has
  // slope -+1), so no halving leaves the sum unchanged and tolerance 0 is never met. All halvings
  // run, down to the table's finest step, and every finest node in the range is used once; a range
  // beyond the table's reach is cut at its last node (e^-548 beyond it here).
  using modjscc::quadrature::detail::SinhTable;
  const Case c{"exp(-|x|)", [](double x) { return std::exp(-std::abs(x)); }, -1e4, 1e4, 2.0};
  const double finest = SinhTable::coarsest_step / (1 << SinhTable::max_level);
  const long last = static_cast<long>(SinhTable::s_max / finest);
  const AdaptiveResult r = sinh_rule(c, 0.0);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.panels, SinhTable::max_level);
  EXPECT_EQ(r.evaluations, 2 * last + 1);
  EXPECT_NEAR(r.value, c.exact + finest * finest / 6, 1e-11);
}

}  // namespace
