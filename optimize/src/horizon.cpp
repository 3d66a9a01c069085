#include "modjscc/optimize/horizon.hpp"

#include <functional>
#include <map>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/setting.hpp"
#include "modjscc/optimize/steady_state.hpp"
#include "modjscc/quadrature/sdr.hpp"

namespace modjscc::optimize {
namespace {

// P_{t|t}, t = 1..horizon, for a scheme given its SDR at the step's SI ratio and P_{t|t-1}.
std::vector<double> filtered_variances(const ControlSetup& setup, const SiModel& si, int horizon,
                                       const std::function<double(double, double)>& sdr) {
  std::vector<double> filtered(static_cast<std::size_t>(horizon));
  double predicted = setup.sigma_w2();
  for (int t = 0; t < horizon; ++t) {
    filtered[t] = predicted / sdr(si.si_noise_ratio(predicted), predicted);
    predicted = setup.lambda() * setup.lambda() * filtered[t] + setup.sigma_w2();
  }
  return filtered;
}

// Jbar_T for T = 1..horizon from the filtered variances. With time-invariant weights S_t of
// the horizon-T problem is s_{T+1-t}, s_0 = q, s_{k+1} = q + lambda^2 r s_k/(s_k + r).
std::vector<double> average_costs(const ControlSetup& setup, const std::vector<double>& filtered) {
  const std::size_t horizon = filtered.size();
  const double lambda = setup.lambda(), q = setup.q(), r = setup.r(), w = setup.sigma_w2();
  std::vector<double> s(horizon + 1);
  s[0] = q;
  for (std::size_t k = 0; k < horizon; ++k) s[k + 1] = q + lambda * lambda * r * s[k] / (s[k] + r);
  std::vector<double> costs(horizon);
  for (std::size_t T = 1; T <= horizon; ++T) {
    double total = s[T] * w;  // S_1 E[X_1^2]
    for (std::size_t t = 1; t <= T; ++t) {
      const double next = s[T - t];  // S_{t+1}
      const double gain = lambda * next / (next + r);
      total += w * next + gain * gain * (next + r) * filtered[t - 1];
    }
    costs[T - 1] = total / static_cast<double>(T);
  }
  return costs;
}

}  // namespace

HorizonCosts horizon_costs(const ControlSetup& setup, const SiModel& si, int horizon,
                           CoefficientSchedule schedule, const EncoderSearchOptions& options) {
  if (horizon < 1 || horizon > 20000) throw invalid_parameter("horizon", horizon, "[1, 20000]");
  const double gain = 1 + setup.snr();
  HorizonCosts costs;
  costs.two_sided = average_costs(
      setup, filtered_variances(setup, si, horizon,
                                [&](double s2, double) { return gain * (1 + 1 / s2); }));
  costs.linear = average_costs(
      setup,
      filtered_variances(setup, si, horizon, [&](double s2, double) { return gain + 1 / s2; }));
  quadrature::SdrOptions accurate;
  accurate.relative_tolerance = 1e-10;
  // The modulo SDR at a step's SI ratio: of the steady-state coefficients, or re-optimized.
  std::function<double(double)> sdr_at;
  if (schedule == CoefficientSchedule::fixed) {
    const ModuloSteadyState steady = optimal_modulo_steady_state(setup, si, options);
    const ModuloEncoder encoder(steady.alpha, steady.beta, steady.delta, steady.representative);
    sdr_at = [&, encoder](double s2) {
      return quadrature::sdr_modulo(encoder, Setting(1.0, s2, setup.snr()), accurate).sdr;
    };
  } else {
    sdr_at = [&](double s2) {
      return optimize_encoder(Setting(1.0, s2, setup.snr()), options).sdr;
    };
  }
  // Once P has settled (or with a fixed ratio, from the start) the ratio repeats exactly: one
  // evaluation per distinct ratio.
  auto modulo_sdr = [&, cache = std::map<double, double>()](double s2, double) mutable {
    const auto known = cache.find(s2);
    return known != cache.end() ? known->second : cache[s2] = sdr_at(s2);
  };
  costs.modulo = average_costs(setup, filtered_variances(setup, si, horizon, modulo_sdr));
  return costs;
}

}  // namespace modjscc::optimize
