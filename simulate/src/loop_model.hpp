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
class SensorPowerModel {
 public:
  explicit SensorPowerModel(double sigma_w2);
  double state_power() const { return moment_(0, 0); }  // P_{X_t}
  void advance(const Eigen::Matrix2d& A, const Eigen::RowVector2d& assumed_gain,
               double assumed_reference, double filtered, double eta_filtered);

 private:
  double noise_;
  Eigen::Vector2d mean_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d moment_;
};

// The gain and reference the sensor assumes at step t (Schemes 4-5).
struct Assumption {
  Eigen::RowVector2d gain;
  double reference;
};

// What sensor and controller both compute at a step: P_{t|t-1}, P^eta_{t|t} and the sensor's
// power model behind P_{X_t}.
struct SharedVariances {
  explicit SharedVariances(double sigma_w2) : predicted(sigma_w2), power(sigma_w2) {}
  double predicted;         // P_{t|t-1}
  double eta_filtered = 0;  // P^eta_{t|t}: eta_1 is known
  SensorPowerModel power;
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
  double noise_power(double predicted) const { return si_.noise_power(predicted); }
  double reference() const { return traits_.uses_reference ? options_.reference : 0.0; }

  // P_{t|t} of the shared recursion for the codes with a closed form (two-sided, linear).
  double closed_form_filtered_variance(const SharedVariances& v) const;
  // True where a run's shared recursion leaves the nominal one: the linear code sending the
  // state at randomized scaling, whose P_{t|t} depends on the drawn P_{X_t}.
  bool shared_recursion_depends_on_draws() const {
    return randomized_scaling_ && traits_.code == SensorCode::linear;
  }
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
  StepEstimate two_sided_estimate(double x, double y, double channel_noise, double prediction,
                                  double predicted, double pz) const;

  const ControlSetup& setup_;
  const SiModel& si_;
  const SimulationOptions& options_;
  SchemeTraits traits_;
  bool randomized_scaling_;  // the sensor draws its L_t (and R_t) at each step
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
