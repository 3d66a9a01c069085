// A tour of the library: power, SDR and the exact decoder of the paper's tuple, the optimum at a
// setting and from the shipped tables, and the steady-state and finite-horizon control costs.
#include <cmath>
#include <cstdio>
#include <modjscc/core/control_cost.hpp>
#include <modjscc/core/encoder.hpp>
#include <modjscc/core/setting.hpp>
#include <modjscc/optimize/coefficient_table.hpp>
#include <modjscc/optimize/encoder_search.hpp>
#include <modjscc/optimize/horizon.hpp>
#include <modjscc/optimize/steady_state.hpp>
#include <modjscc/quadrature/posterior.hpp>
#include <modjscc/quadrature/power.hpp>
#include <modjscc/quadrature/sdr.hpp>

int main() {
  using namespace modjscc;
  // The captions' tuple (alpha, beta, Delta) = (0.75, -1.18, 3.2), a centroid encoder, at unit
  // power, at SNR 10 dB with P_Z/P_X = 0.2346 (SI correlation 0.9).
  const ModuloEncoder f(0.75, -1.18, 3.2, Representative::centroid);
  const double power = quadrature::encoder_power(f);
  const ModuloEncoder unit = f.scaled(1 / std::sqrt(power));
  const auto result = quadrature::sdr_modulo(unit, Setting::from_snr_db(1.0, 0.2346, 10.0));
  std::printf("E[A^2] = %.4f; at unit power SDR = %.4f dB (error <= %.1e)\n", power,
              to_db(result.sdr), result.error_estimate);

  // The exact decoder in the general form closed-loop simulators need: prior N(mu, v),
  // SI noise P_Z, encoder applied to X / sqrt(P_enc).
  const quadrature::PosteriorModel decoder(unit, {/*mu*/ 0.0, /*v*/ 1.3, /*P_Z*/ 0.125,
                                                  /*P_enc*/ 1.3, /*SNR*/ 3.98});
  std::printf("E[X | B = 0.4, Y = 0.7] = %.6f\n", decoder.mean(/*b*/ 0.4, /*y*/ 0.7));

  // The optimum encoder at a setting, and from the shipped tables at any point of their grid
  // (SNR -10..40 dB, P_X/P_Z -10..30 dB), e.g. as the SI quality moves in a simulation.
  const auto best = optimize::optimize_encoder(Setting::from_snr_db(1.0, 0.1, 10.0));
  std::printf("optimum (%.4f, %.4f, %.4f): SDR %.4f dB, %s\n", best.alpha, best.beta, best.delta,
              to_db(best.sdr), optimize::to_string(best.status).c_str());
  const auto table = optimize::CoefficientTable::shipped(Representative::lattice);
  const ModuloEncoder g = table.at(/*snr_db*/ 12.3, /*px_over_pz_db*/ 7.8);  // unit power
  std::printf("table at (12.3 dB, 7.8 dB): (%.4f, %.4f, %.4f)\n", g.alpha(), g.beta(), g.delta());

  // Steady-state costs: Theorem 2's bound and Theorem 1's (its Gaussian approximation of the
  // estimation error, docs/control.md) with jointly optimized coefficients.
  const ControlSetup plant(/*lambda*/ 2, /*sigma_W^2*/ 1, /*SNR*/ from_db(6), /*q*/ 5, /*r*/ 1);
  const SiModel si = SiModel::sensor_noise(0.125);
  const double impossibility = two_sided_steady_state(plant, si).cost;
  const auto modulo = optimize::optimal_modulo_steady_state(plant, si);
  std::printf("steady state: no scheme below %.4f; Theorem 1 for the modulo scheme %.4f\n",
              impossibility, modulo.state.cost);
  // Jbar_T of the three schemes for T = 1..100.
  const auto curves = optimize::horizon_costs(plant, si, 100, optimize::CoefficientSchedule::fixed);
  std::printf("Jbar_100: two-sided %.4f, linear %.4f, modulo %.4f\n", curves.two_sided.back(),
              curves.linear.back(), curves.modulo.back());
}
