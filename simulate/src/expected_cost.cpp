#include "modjscc/simulate/expected_cost.hpp"

#include <stdexcept>

namespace modjscc::simulate {

std::vector<double> expected_running_cost(const ControlSetup& setup,
                                          const std::vector<double>& gains,
                                          const std::vector<double>& predicted,
                                          const std::vector<double>& filtered) {
  const std::size_t horizon = gains.size();
  // The caller's mistake, not bad input: no parameter_error, which the faces report as the user's.
  if (horizon == 0 || predicted.size() != horizon || filtered.size() != horizon)
    throw std::logic_error(
        "expected_running_cost: gains, predicted and filtered must have "
        "the same non-zero length");
  const double lambda = setup.lambda(), q = setup.q(), r = setup.r();
  std::vector<double> costs(horizon);
  double estimate_power = predicted[0] - filtered[0];  // M_1
  double total = 0;
  for (std::size_t t = 0; t < horizon; ++t) {
    const double gain = gains[t], loop = lambda - gain;
    total += q * (estimate_power + filtered[t]) + r * gain * gain * estimate_power;
    costs[t] = total / static_cast<double>(t + 1);
    const double next_predicted = lambda * lambda * filtered[t] + setup.sigma_w2();
    if (t + 1 == horizon) {
      costs[t] +=
          q * (loop * loop * estimate_power + next_predicted) / static_cast<double>(horizon);
    } else {
      estimate_power = loop * loop * estimate_power + predicted[t + 1] - filtered[t + 1];
    }
  }
  return costs;
}

}  // namespace modjscc::simulate
