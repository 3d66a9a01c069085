#pragma once
// The part of a closed-loop run that does not depend on its random draws: the control gains,
// the codecs, and one step of the variance recursion sensor and controller share.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "modjscc/simulate/closed_loop.hpp"
#include "modjscc/simulate/linear_codec.hpp"
#include "modjscc/simulate/modulo_codec.hpp"
#include "modjscc/simulate/random_streams.hpp"
#include "modjscc/simulate/two_sided_codec.hpp"

namespace modjscc::simulate {

// The sensor's model of the second moments of z_t = (X_t, eta_t) in Schemes 4-5 (paper eqs.
// (Recursive state power) and (Covariance Recursive)), driven by the gain and reference it
// assumes: z_{t+1} = F z_t + B L' ztilde_{t|t} + (W_t, 0) + (0, R'), F = A - B L', with the
// estimation error ztilde uncorrelated with the estimate and of covariance diag(P_{t|t},
// P^eta_{t|t}). For Scheme 4 (no reference, L'_eta = 0) the X row is the paper's scalar
// recursion P_X' = sigma_W^2 + (lambda - L')^2 P_X + L'(2 lambda - L') P_{t|t}.
//
// Two such models run side by side: one driven by the assumed gain and reference (compound),
// one by the true ones (oracle: then the moments are the true E[z_t z_t^T], since the estimation
// error is uncorrelated with the estimate); current_step takes one step of the first kind from
// the second.
class SensorPowerModel {
 public:
  // z_1 = (W_0, eta_1).
  SensorPowerModel(double sigma_w2, PxRecursion recursion, double eta_1);
  double state_power() const { return reported_; }  // P_{X_t}
  void advance(const Eigen::Matrix2d& A, const Eigen::RowVector2d& assumed_gain,
               double assumed_reference, const Eigen::RowVector2d& true_gain, double true_reference,
               double filtered, double eta_filtered);

 private:
  struct Moments {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    Eigen::Matrix2d second;
  };
  // z_{t+1}'s moments from z_t's under gain `gain` and reference `reference`.
  Moments step(const Moments& from, const Eigen::Matrix2d& A, const Eigen::RowVector2d& gain,
               double reference, double filtered, double eta_filtered) const;

  double noise_;
  PxRecursion recursion_;
  Moments assumed_, true_;
  double reported_;
};

// The gain and reference the sensor assumes at step t (Schemes 4-5), next to the true ones.
struct Assumption {
  Eigen::RowVector2d gain;
  double reference;
  Eigen::RowVector2d true_gain;
  double true_reference;
};

// One loop's variance recursion: P_{t|t-1}, P^eta_{t|t} and the sensor's power model behind
// P_{X_t}.
struct LoopVariances {
  LoopVariances(double sigma_w2, PxRecursion recursion, double eta_1)
      : predicted(sigma_w2), power(sigma_w2, recursion, eta_1) {}
  double predicted;         // P_{t|t-1}
  double eta_filtered = 0;  // P^eta_{t|t}: eta_1 is known
  SensorPowerModel power;
};

// The variances of the linear code's loop without SI at power factor 0.925, run beside the
// modulo code's under ModuloMse::linear_minus_1db: Fig. 5's code took the modulo code's MSE
// from the linear code's SNR P_{t|t-1}/P_X.
struct LinearCompanion : LoopVariances {
  using LoopVariances::LoopVariances;
  static constexpr double power_factor = 0.925;
};

// What sensor and controller both compute at a step.
struct SharedVariances : LoopVariances {
  SharedVariances(double sigma_w2, PxRecursion recursion, double eta_1, bool with_companion)
      : LoopVariances(sigma_w2, recursion, eta_1) {
    if (with_companion) companion.emplace(sigma_w2, recursion, eta_1);
  }
  std::optional<LinearCompanion> companion;  // ModuloMse::linear_minus_1db only
};

// One step's channel input A_t and the controller's estimate Xhat_{t|t}, with (modulo code
// only) its posterior variance.
struct StepEstimate {
  double channel_input = 0, mean = 0, variance = 0;
};

// Everything a run needs that does not depend on its random draws.
class LoopModel {
 public:
  // Options already validated: an encoder wherever the traits use the modulo code.
  LoopModel(const ControlSetup& setup, const SiModel& si, const SimulationOptions& options);

  const ControlSetup& setup() const { return setup_; }
  const SiModel& si() const { return si_; }
  const SimulationOptions& options() const { return options_; }
  const SchemeTraits& traits() const { return traits_; }
  const Eigen::RowVector2d& gain(int t) const { return gains_[t]; }  // L_{t+1}
  double reference() const { return traits_.uses_reference ? options_.reference : 0.0; }
  // Scheme 5's eta_1 = etahat_1: R (EtaStart::reference, the paper's start) or 0.
  double eta_1() const {
    return options_.shortcuts.eta_start == EtaStart::reference ? reference() : 0.0;
  }
  const Shortcuts& shortcuts() const { return options_.shortcuts; }
  // The shared recursion at t = 1.
  SharedVariances initial_variances() const {
    return SharedVariances(setup_.sigma_w2(), options_.px_recursion, eta_1(),
                           traits_.uses_modulo_code && !traits_.sends_innovation &&
                               shortcuts().modulo_mse == ModuloMse::linear_minus_1db);
  }

  // The P_{X_t} the sensor normalizes by: its power model's, times the power factor.
  double sensor_power(const SharedVariances& v) const {
    return shortcuts().power_factor * v.power.state_power();
  }
  // The SI noise P_Z at P_{t|t-1} = `predicted` (or, with SiNoise::state_power, at the sensor's
  // P_X); infinite where the decoder gets no SI.
  double noise_power(double predicted, double sensor_power) const;

  // True where the shared recursion's P_{t|t} has a closed form: the two-sided and linear
  // codes, and the modulo code under a ModuloMse shortcut; the modulo code's SDR otherwise.
  bool has_closed_form() const { return closed_form_; }
  double closed_form_filtered_variance(const SharedVariances& v) const;
  // True where a run's shared recursion leaves the nominal one: a closed form sending the
  // state at randomized scaling, whose P_{t|t} depends on the drawn P_{X_t}.
  bool shared_recursion_depends_on_draws() const {
    return randomized_scaling_ && !traits_.sends_innovation && closed_form_;
  }
  // The controller filters with its decoder's posterior variance (the modulo code sending the
  // state, no ModuloMse shortcut), not with the shared recursion's P_{t|t}.
  bool filters_with_posterior_variance() const { return filters_with_posterior_; }
  // The ends of the sensor's gain range at step t (0-based), worst case first.
  GainRange gain_range(int t) const;
  // What the sensor assumes at step t: the worst case, or its draws at randomized scaling.
  Assumption worst_case(int t) const;
  Assumption assumption(int t, RandomStream& scaling) const;
  // The shared recursion from step t to t + 1, given its P_{t|t}.
  void advance(SharedVariances& v, double filtered, const Assumption& assumed) const;

  // What the sensor sends for state x, SI y and prediction N(prediction, predicted), and what
  // the controller decodes from it (SI noise pz, the sensor's P_{X_t} `state_power`).
  StepEstimate estimate(double x, double y, double channel_noise, double prediction,
                        double predicted, double pz, double state_power) const;

 private:
  // P_{t|t} of the linear companion (no SI, its own power factor).
  double companion_filtered_variance(const LinearCompanion& c) const;
  // One loop's recursion from step t to t + 1, given its P_{t|t}.
  void advance_loop(LoopVariances& v, double filtered, const Assumption& assumed) const;
  StepEstimate two_sided_estimate(double x, double y, double channel_noise, double prediction,
                                  double predicted, double pz) const;

  const ControlSetup& setup_;
  const SiModel& si_;
  const SimulationOptions& options_;
  SchemeTraits traits_;
  bool randomized_scaling_;  // the sensor draws its L_t (and R_t) at each step
  bool closed_form_, filters_with_posterior_;
  std::vector<Eigen::RowVector2d> gains_;
  // With control_weight_range: the gains of r' = high (the worst case) and of r' = low.
  std::vector<Eigen::RowVector2d> worst_gains_, other_gains_;
  Eigen::Matrix2d A_;
  TwoSidedController two_sided_;
  LinearController linear_;
  std::optional<ModuloSensor> modulo_sensor_;
  std::optional<ModuloController> modulo_controller_;
};

}  // namespace modjscc::simulate
