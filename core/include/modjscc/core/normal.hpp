#pragma once
/// \file
/// The standard normal distribution in the log domain, and its moments over an interval.
///
/// Cell probabilities span hundreds of orders of magnitude at high SNR, and `Phi(h) - Phi(l)`
/// cancels to zero in the tails, so everything here is computed from the tail that does not
/// cancel and returned as a logarithm where it may underflow.

#include <limits>

namespace modjscc::normal {

inline constexpr double infinity = std::numeric_limits<double>::infinity();

/// log of the standard normal density phi(x).
double log_pdf(double x);
/// The standard normal density phi(x).
double pdf(double x);
/// log Phi(x), accurate for every finite x (asymptotic series below x = -36).
double log_cdf(double x);
/// log Q(x) = log(1 - Phi(x)).
inline double log_survival(double x) {
  return log_cdf(-x);
}
/// log(Phi(b) - Phi(a)) for a < b (either may be infinite), without cancellation.
double log_interval_mass(double a, double b);
/// log(1 - exp(t)) for t < 0, accurate near 0 and for large |t|.
double log1m_exp(double t);
/// log(exp(a) + exp(b)), safe for -inf arguments.
double log_add_exp(double a, double b);

/// Moments of a standard normal truncated to [a, b].
struct TruncatedMoments {
  double log_mass;  ///< log(Phi(b) - Phi(a))
  double mean;      ///< E[X | a <= X <= b]
  double variance;  ///< Var[X | a <= X <= b], never negative
};

/// Moments of the standard normal on [a, b], a < b, either end possibly infinite.
/// Mean and variance come from the density ratios phi(end)/mass in the log domain, so they
/// stay finite (the mean inside [a, b]) even when the mass underflows.
TruncatedMoments truncated_moments(double a, double b);

}  // namespace modjscc::normal
