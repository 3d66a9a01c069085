#include "modjscc/optimize/steady_state.hpp"

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/setting.hpp"
#include "modjscc/quadrature/power.hpp"
#include "modjscc/quadrature/sdr.hpp"

namespace modjscc::optimize {

ModuloSteadyState modulo_steady_state(const ControlSetup& setup, const SiModel& si,
                                      const ModuloEncoder& encoder) {
  const double power = quadrature::encoder_power(encoder);
  if (power > 1 + 1e-12)
    throw invalid_parameter("power", power,
                            "[0, 1]: E[A^2] of the given coefficients exceeds 1 (normalize them)");
  quadrature::SdrOptions accurate;
  accurate.relative_tolerance = 1e-10;
  auto sdr = [&](double s2) {
    return quadrature::sdr_modulo(encoder, Setting(1.0, s2, setup.snr()), accurate).sdr;
  };
  // The modulo scheme's SDR lies between the linear scheme's and the two-sided bound's at
  // every P, so its fixed point lies between theirs.
  double lower = 0, upper = 0;
  if (!si.is_correlation_model()) {
    lower = two_sided_steady_state(setup, si).P;
    upper = linear_steady_state(setup, si).P * (1 + 1e-12);
  }
  ModuloSteadyState result;
  result.state = scheme_steady_state(setup, si, sdr, lower, upper);
  result.alpha = encoder.alpha();
  result.beta = encoder.beta();
  result.delta = encoder.delta();
  result.power = power;
  result.representative = encoder.representative();
  result.optimized_for_P = result.state.P;
  result.message = "given coefficients";
  return result;
}

ModuloSteadyState optimal_modulo_steady_state(const ControlSetup& setup, const SiModel& si,
                                              const EncoderSearchOptions& options) {
  int optimizations = 0;
  auto optimum_at = [&](double P) {
    ++optimizations;
    const auto r = optimize_encoder(Setting(1.0, si.si_noise_ratio(P), setup.snr()), options);
    if (r.status == SearchStatus::failed)
      throw std::runtime_error("encoder optimization failed: " + r.message);
    return r;
  };
  double P_coefficients = 1.0;  // model (b): the SI ratio does not depend on P
  if (!si.is_correlation_model()) {
    const double lambda2 = setup.lambda() * setup.lambda(), w = setup.sigma_w2();
    auto g = [&](double P) { return P - lambda2 * P / optimum_at(P).sdr - w; };
    const double lower = two_sided_steady_state(setup, si).P;
    const double upper = linear_steady_state(setup, si).P;
    const double g_lower = g(lower), g_upper = g(upper);
    if (g_lower >= 0) {
      P_coefficients = lower;
    } else if (g_upper <= 0) {
      P_coefficients = upper;
    } else {
      // The optimized SDR is accurate to ~1e-8: solving further only chases its noise.
      std::uintmax_t iterations = 40;
      const auto [a, b] = boost::math::tools::toms748_solve(
          g, lower, upper, g_lower, g_upper,
          [](double x, double y) { return std::abs(x - y) <= 1e-9 * std::abs(x); }, iterations);
      P_coefficients = 0.5 * (a + b);
    }
  }
  const auto best = optimum_at(P_coefficients);
  ModuloSteadyState result = modulo_steady_state(setup, si, best.encoder());
  result.optimized_for_P = si.is_correlation_model() ? result.state.P : P_coefficients;
  result.coupling_gap = std::abs(result.optimized_for_P - result.state.P) / result.state.P;
  result.optimizations = optimizations;
  result.message = si.is_correlation_model()
                       ? "coefficients optimized at the fixed SI ratio"
                       : "coefficients optimized at the fixed point they produce (coupled solve)";
  return result;
}

}  // namespace modjscc::optimize
