#pragma once
// What the posterior tests (test_posterior, test_codecs) write from scratch, independently of the
// library: Gaussian densities, the Gaussian centroid of a cell in long double, and the decoder
// cases they sweep.

#include <boost/math/special_functions/erf.hpp>
#include <cmath>
#include <sstream>
#include <string>

#include "modjscc/core/encoder.hpp"
#include "modjscc/quadrature/posterior.hpp"

namespace modjscc::test {

inline constexpr double log_2pi = 1.83787706640934548356;

inline double log_gaussian(double x, double mean, double variance) {
  const double d = x - mean;
  return -0.5 * (d * d / variance + std::log(variance) + log_2pi);
}

// E[Xn | Xn in [a, b)], Xn ~ N(0,1), in long double from the tail that does not cancel.
inline double centroid(double a, double b) {
  if (b <= 0) return -centroid(-b, -a);
  constexpr long double sqrt2 = 1.41421356237309504880168872420969808L;
  const long double la = a, lb = b;
  const long double mass =
      a >= 0 ? 0.5L * (boost::math::erfc(la / sqrt2) - boost::math::erfc(lb / sqrt2))
             : 1.0L - 0.5L * (boost::math::erfc(-la / sqrt2) + boost::math::erfc(lb / sqrt2));
  return static_cast<double>(0.39894228040143267794L *
                             (std::exp(-0.5L * la * la) - std::exp(-0.5L * lb * lb)) / mass);
}

// One encoder and decoder setting.
struct Case {
  double alpha, beta, delta;
  Representative representative;
  quadrature::DecoderSetting setting;
};

inline std::string describe(const Case& c) {
  std::ostringstream out;
  out.precision(17);
  out << "alpha " << c.alpha << ", beta " << c.beta << ", delta " << c.delta << ", "
      << to_string(c.representative) << ", mu " << c.setting.prior_mean << ", v "
      << c.setting.prior_variance << ", pz " << c.setting.pz << ", p_enc " << c.setting.p_enc
      << ", snr " << c.setting.snr;
  return out.str();
}

}  // namespace modjscc::test
