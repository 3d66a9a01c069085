// Scheme 3 in a simulator of your own, through the per-sample API: the sensor sends
// f(Xtilde / sqrt(P)) of the controller's prediction error, and the controller decodes it with
// the exact posterior mean E[X | B, Y]. Neither call allocates.
#include <cmath>
#include <cstdio>
#include <modjscc/core/control_cost.hpp>
#include <modjscc/core/riccati.hpp>
#include <modjscc/core/setting.hpp>
#include <modjscc/optimize/steady_state.hpp>
#include <modjscc/quadrature/power.hpp>
#include <modjscc/simulate/modulo_codec.hpp>
#include <random>

int main() {
  using namespace modjscc;
  // The paper's Fig. 3 plant with the SI of its text (sigma_Z^2 = 1/8), and its encoder at unit
  // power.
  const double lambda = 2, sigma_w2 = 1, snr = from_db(6), q = 5, r = 1, sigma_z2 = 0.125;
  const ControlSetup plant(lambda, sigma_w2, snr, q, r);
  const ModuloEncoder f =
      quadrature::scaled_to_unit_power(ModuloEncoder(0.75, -1.18, 3.2, Representative::centroid));
  const simulate::ModuloSensor sensor(f);
  const simulate::ModuloController controller(f, snr);

  // Steady state: gain L, prediction variance P and the SDR of f there (Theorem 1's cost).
  const double L = steady_state_riccati(lambda, q, r).L;
  const optimize::ModuloSteadyState steady =
      optimize::modulo_steady_state(plant, SiModel::sensor_noise(sigma_z2), f);
  const double P = steady.state.P;

  std::mt19937_64 random(1);
  std::normal_distribution<double> normal;
  double x = std::sqrt(P) * normal(random), prediction = 0, cost = 0;
  const int steps = 200000;
  for (int t = 0; t < steps; ++t) {
    const double y = x + std::sqrt(sigma_z2) * normal(random);  // SI at the controller
    const double a = sensor.encode(x - prediction, P);          // channel input, E[A^2] = 1
    const double b = a + normal(random) / std::sqrt(snr);       // AWGN channel
    const double estimate =
        prediction + controller.decode(b, y - prediction, /*prior mean*/ 0.0, /*prior var*/ P,
                                       /*P_Z*/ sigma_z2, /*P_enc*/ P);
    const double u = -L * estimate;
    cost += q * x * x + r * u * u;
    x = lambda * x + std::sqrt(sigma_w2) * normal(random) + u;
    prediction = lambda * estimate + u;
  }
  std::printf("average cost %.3f over %d steps; Theorem 1 predicts %.3f\n", cost / steps, steps,
              steady.state.cost);
}
