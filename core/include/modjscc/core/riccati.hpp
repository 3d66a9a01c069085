#pragma once
/// \file
/// The scalar LQR Riccati recursion of SPEC §2 for X_{t+1} = lambda X_t + W_t + U_t with cost
/// weights q_t (state) and r_t (control), finite horizon and steady state.

#include <vector>

namespace modjscc {

/// S and the gain L of U_t = -L Xhat_t.
struct RiccatiSolution {
  double S;
  double L;
};

/// The steady state S = q + lambda^2 r S/(S + r), L = lambda S/(S + r): the positive root of
/// S^2 - (q + (lambda^2 - 1) r) S - q r = 0. lambda finite, q >= 0, r > 0; q = 0 with
/// |lambda| < 1 gives S = 0.
RiccatiSolution steady_state_riccati(double lambda, double q, double r);

/// The finite-horizon recursion S_{T+1} = q_{T+1}, L_t = lambda S_{t+1}/(S_{t+1} + r_t),
/// S_t = q_t + lambda^2 r_t S_{t+1}/(S_{t+1} + r_t) for t = T..1. `q` holds q_1..q_{T+1}
/// (T+1 values), `r` holds r_1..r_T; the result's S[t-1] = S_t (T+1 values), L[t-1] = L_t.
struct RiccatiSchedule {
  std::vector<double> S, L;
};
RiccatiSchedule finite_horizon_riccati(double lambda, const std::vector<double>& q,
                                       const std::vector<double>& r);

}  // namespace modjscc
