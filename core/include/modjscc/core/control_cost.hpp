#pragma once
/// \file
/// Steady states and LQG costs of docs/control.md: the estimation fixed point P = lambda^2 P/SDR(P) +
/// sigma_W^2 of each scheme, and J_inf = S sigma_W^2 + (q + (lambda^2 - 1) S) sigma_W^2 /
/// (SDR_inf - lambda^2): Theorem 1 (achievability) with the modulo scheme's SDR, Theorem 2
/// (impossibility) with the two-sided SI benchmark's. For the linear schemes J_inf is exact; for
/// the modulo scheme it takes the loop's estimation error as Gaussian (docs/control.md, "How
/// exact Theorem 1 is").

#include <functional>
#include <stdexcept>
#include <string>

namespace modjscc {

/// The plant X_{t+1} = lambda X_t + W_t + U_t (W ~ N(0, sigma_W^2)), the channel SNR (linear)
/// and the cost weights q >= 0, r > 0. Validated on construction.
class ControlSetup {
 public:
  /// Throws invalid_parameter for a non-finite lambda, sigma_w2 or snr <= 0, q < 0 or r <= 0.
  ControlSetup(double lambda, double sigma_w2, double snr, double q, double r);
  double lambda() const noexcept { return lambda_; }      ///< plant gain lambda
  double sigma_w2() const noexcept { return sigma_w2_; }  ///< process noise variance sigma_W^2
  double snr() const noexcept { return snr_; }            ///< channel SNR (linear)
  double q() const noexcept { return q_; }                ///< state cost weight
  double r() const noexcept { return r_; }                ///< control cost weight

 private:
  double lambda_, sigma_w2_, snr_, q_, r_;
};

/// The two SI models of docs/control.md: (a) a sensor Y = X + Z with fixed noise variance sigma_Z^2, so
/// P_Z/P_X = sigma_Z^2/P moves with the prediction variance P (the paper's text); (b) a fixed
/// correlation rho_c with the normalized innovation, P_Z/P_X = (1 - rho_c^2)/rho_c^2 at every
/// step (the authors' code, and the paper's Figs. 3-5).
class SiModel {
 public:
  /// Model (a): Y = X + Z with Z ~ N(0, sigma_z2), sigma_z2 > 0.
  static SiModel sensor_noise(double sigma_z2);
  /// Model (b): correlation rho_c in (0, 1) with the normalized innovation.
  static SiModel correlation(double rho_c);

  /// True for model (b), whose SI ratio is the same at every step.
  bool is_correlation_model() const noexcept { return correlation_model_; }
  /// P_Z/P_X at prediction variance P.
  double si_noise_ratio(double prediction_variance) const;
  /// The SI noise power P_Z at prediction variance P: sigma_Z^2 (a), or P (1 - rho_c^2)/rho_c^2
  /// (b).
  double noise_power(double prediction_variance) const;
  /// sigma_Z^2 (model a) or rho_c (model b).
  double parameter() const noexcept { return parameter_; }
  /// "SI noise sigma_Z^2 = ..." or "SI correlation rho_c = ...".
  std::string describe() const;

 private:
  SiModel(bool correlation_model, double parameter)
      : correlation_model_(correlation_model), parameter_(parameter) {}
  bool correlation_model_;
  double parameter_;
};

/// Thrown when a setup has no finite steady-state cost (SDR_inf <= lambda^2: the channel cannot
/// keep the estimation error bounded).
class no_steady_state : public std::domain_error {
 public:
  using std::domain_error::domain_error;
};

/// A steady state: prediction variance P = P_{t+1|t}, rho = P_X/(P_X + P_Z) at it, the SDR and
/// the cost J_inf.
struct SteadyState {
  double P, rho, sdr, cost;
};

/// J_inf for a scheme whose steady-state SDR is `sdr`; throws no_steady_state if sdr <= lambda^2.
double steady_state_cost(const ControlSetup& setup, double sdr);

/// Scheme 1's steady state (two-sided SI, the benchmark of Theorem 2), in closed form.
SteadyState two_sided_steady_state(const ControlSetup& setup, const SiModel& si);
/// Scheme 2's steady state (linear), in closed form.
SteadyState linear_steady_state(const ControlSetup& setup, const SiModel& si);

/// The fixed point of a scheme given its SDR as a function of s2 = P_Z/P_X (docs/control.md), by a
/// bracketed root solve (TOMS 748) to 1e-15 relative. [lower, upper], when given (lower > 0),
/// is a hint; where it does not bracket the fixed point, the bracket is found from sigma_W^2
/// upwards. Throws no_steady_state when there is none.
SteadyState scheme_steady_state(const ControlSetup& setup, const SiModel& si,
                                const std::function<double(double)>& sdr_of_ratio, double lower = 0,
                                double upper = 0);

}  // namespace modjscc
