#include "modjscc/core/control_cost.hpp"

#include <boost/math/tools/roots.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>

#include "modjscc/core/closed_forms.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/riccati.hpp"
#include "modjscc/core/setting.hpp"

namespace modjscc {

ControlSetup::ControlSetup(double lambda, double sigma_w2, double snr, double q, double r)
    : lambda_(require_finite("lambda", lambda)),
      sigma_w2_(require_positive("sigma_w2", sigma_w2)),
      snr_(require_positive("snr", snr)),
      q_(require_non_negative("q", q)),
      r_(require_positive("r", r)) {}

SiModel SiModel::sensor_noise(double sigma_z2) {
  return SiModel(false, require_positive("sigma_z2", sigma_z2));
}

SiModel SiModel::correlation(double rho_c) {
  return SiModel(true, require_open_interval("si_correlation", rho_c, 0.0, 1.0));
}

double SiModel::si_noise_ratio(double prediction_variance) const {
  return correlation_model_ ? si_noise_ratio_from_correlation(parameter_)
                            : parameter_ / prediction_variance;
}

double SiModel::noise_power(double prediction_variance) const {
  return correlation_model_ ? si_noise_ratio_from_correlation(parameter_) * prediction_variance
                            : parameter_;
}

std::string SiModel::describe() const {
  return correlation_model_ ? "SI correlation rho_c = " + format_number(parameter_)
                            : "SI noise sigma_Z^2 = " + format_number(parameter_);
}

double steady_state_cost(const ControlSetup& setup, double sdr) {
  const double lambda2 = setup.lambda() * setup.lambda();
  if (!(sdr > lambda2))
    throw no_steady_state("no finite steady-state cost: SDR_inf = " + format_number(sdr) +
                          " <= lambda^2 = " + format_number(lambda2) +
                          " (the channel cannot keep the estimation error bounded)");
  const double S = steady_state_riccati(setup.lambda(), setup.q(), setup.r()).S;
  return S * setup.sigma_w2() +
         (setup.q() + (lambda2 - 1) * S) * setup.sigma_w2() / (sdr - lambda2);
}

namespace {

// The positive root of a x^2 + b x + c = 0 with a > 0 > c, without cancellation.
double positive_root(double a, double b, double c) {
  const double root = std::sqrt(b * b - 4 * a * c);
  return b <= 0 ? (root - b) / (2 * a) : 2 * c / (-b - root);
}

SteadyState state_at(const ControlSetup& setup, const SiModel& si, double P, double sdr) {
  const double s2 = si.si_noise_ratio(P);
  return {P, 1 / (1 + s2), sdr, steady_state_cost(setup, sdr)};
}

// With a fixed SI ratio the SDR is the same at every step: P = sigma_W^2/(1 - lambda^2/SDR).
SteadyState correlation_model_state(const ControlSetup& setup, const SiModel& si, double sdr) {
  const double lambda2 = setup.lambda() * setup.lambda();
  steady_state_cost(setup, sdr);  // throws when there is no steady state
  return state_at(setup, si, setup.sigma_w2() / (1 - lambda2 / sdr), sdr);
}

}  // namespace

SteadyState two_sided_steady_state(const ControlSetup& setup, const SiModel& si) {
  const double gain = 1 + setup.snr();
  if (si.is_correlation_model())
    return correlation_model_state(setup, si, gain * (1 + 1 / si.si_noise_ratio(1)));
  // P = lambda^2 (sigma_Z^2 || P)/(1 + SNR) + sigma_W^2, a quadratic in P.
  const double z = si.parameter(), w = setup.sigma_w2(), lambda2 = setup.lambda() * setup.lambda();
  const double P = positive_root(gain, gain * (z - w) - lambda2 * z, -w * z * gain);
  return state_at(setup, si, P, gain * (1 + P / z));
}

SteadyState linear_steady_state(const ControlSetup& setup, const SiModel& si) {
  const double gain = 1 + setup.snr();
  if (si.is_correlation_model())
    return correlation_model_state(setup, si, gain + 1 / si.si_noise_ratio(1));
  // P = lambda^2 P/(1 + SNR + P/sigma_Z^2) + sigma_W^2, a quadratic in P.
  const double z = si.parameter(), w = setup.sigma_w2(), lambda2 = setup.lambda() * setup.lambda();
  const double P = positive_root(1 / z, gain - lambda2 - w / z, -w * gain);
  return state_at(setup, si, P, gain + P / z);
}

SteadyState scheme_steady_state(const ControlSetup& setup, const SiModel& si,
                                const std::function<double(double)>& sdr_of_ratio, double lower,
                                double upper) {
  if (si.is_correlation_model())
    return correlation_model_state(setup, si, sdr_of_ratio(si.si_noise_ratio(1)));
  const double lambda2 = setup.lambda() * setup.lambda(), w = setup.sigma_w2();
  // g(P) = P - lambda^2 P/SDR(P) - sigma_W^2: negative at P = sigma_W^2, positive once
  // SDR(P) > lambda^2 P/(P - sigma_W^2).
  auto g = [&](double P) { return P - lambda2 * P / sdr_of_ratio(si.si_noise_ratio(P)) - w; };
  auto search_upwards = [&] {
    lower = w;
    upper = 2 * w;
    for (int i = 0; g(upper) <= 0; ++i, upper *= 2) {
      lower = upper;
      if (i == 200)
        throw no_steady_state("no steady state: the scheme's SDR stays below lambda^2 = " +
                              format_number(lambda2) + " as P grows");
    }
  };
  if (!(lower > 0 && upper > lower)) search_upwards();
  double g_lower = g(lower), g_upper = g(upper);
  if (!(g_lower <= 0 && g_upper >= 0)) {  // the hint does not bracket it: search instead
    search_upwards();
    g_lower = g(lower);
    g_upper = g(upper);
  }
  if (g_lower == 0) return state_at(setup, si, lower, sdr_of_ratio(si.si_noise_ratio(lower)));
  if (g_upper == 0) return state_at(setup, si, upper, sdr_of_ratio(si.si_noise_ratio(upper)));
  std::uintmax_t iterations = 200;
  const auto [a, b] = boost::math::tools::toms748_solve(
      g, lower, upper, g_lower, g_upper, boost::math::tools::eps_tolerance<double>(50), iterations);
  const double P = 0.5 * (a + b);
  return state_at(setup, si, P, sdr_of_ratio(si.si_noise_ratio(P)));
}

}  // namespace modjscc
