#pragma once
/// \file
/// The expected running average-stage cost of a closed loop whose controller runs the Kalman
/// recursion P_{t|t} = P_{t|t-1}/SDR_t with an estimate orthogonal to its error: exact for the
/// linear schemes, Theorem 1's Gaussian approximation for the modulo scheme.

#include <vector>

#include "modjscc/core/control_cost.hpp"

namespace modjscc::simulate {

/// With M_t = E[Xhat_{t|t}^2]: E[X_t^2] = M_t + P_{t|t}, M_1 = P_{1|0} - P_{1|1},
/// M_{t+1} = (lambda - L_t)^2 M_t + P_{t+1|t} - P_{t+1|t+1}, stage cost q E[X_t^2] + r L_t^2 M_t,
/// and at t = T the terminal q E[X_{T+1}^2] = q ((lambda - L_T)^2 M_T + P_{T+1|T}).
/// Returns Jbar_t, t = 1..T: the running average of the stage costs, the terminal cost added at
/// T. `gains` L_1..L_T, `predicted` P_{t|t-1} and `filtered` P_{t|t} for t = 1..T. Throws
/// std::logic_error (a programming error, not bad input: no invalid_parameter) unless the three
/// have the same non-zero size.
std::vector<double> expected_running_cost(const ControlSetup& setup,
                                          const std::vector<double>& gains,
                                          const std::vector<double>& predicted,
                                          const std::vector<double>& filtered);

}  // namespace modjscc::simulate
