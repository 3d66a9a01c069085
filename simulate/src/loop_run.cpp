#include "loop_run.hpp"

#include <cmath>
#include <string>

#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::simulate {
namespace {

// The state of one run between steps, and the step that advances it.
class LoopRun {
 public:
  LoopRun(const LoopModel& model, const SdrSchedule& schedule, std::uint64_t run)
      : model_(model),
        schedule_(schedule),
        run_(run),
        sigma_w_(std::sqrt(model.setup().sigma_w2())),
        channel_noise_sd_(1 / std::sqrt(model.setup().snr())),
        plant_(model.options().seed, run, Stream::plant_noise),
        side_(model.options().seed, run, Stream::side_information),
        channel_(model.options().seed, run, Stream::channel),
        // Shared draws: every run reads run 0's scaling stream.
        scaling_(model.options().seed, model.shortcuts().draw == Draw::shared ? 0 : run,
                 Stream::scaling),
        x_(sigma_w_ * plant_.normal()),  // X_1 = W_0
        shared_(model.initial_variances()),
        predicted_(model.setup().sigma_w2()) {
    if (model.shortcuts().first_state == FirstState::zero) x_ = 0;  // W_0 drawn all the same
    eta_ = eta_estimate_ = model.eta_1();
  }

  // Step t + 1 (t from 0): returns its stage cost and adds A_t^2 to the run's power.
  double step(int t);
  // The terminal cost at z_{T+1} = (X_{T+1}, eta_{T+1}).
  double terminal_cost() const { return stage_cost(x_, eta_, 0.0); }
  double power() const { return power_; }

 private:
  StepEstimate observe_and_decode(int t);
  double stage_cost(double state, double eta, double control) const;

  const LoopModel& model_;
  const SdrSchedule& schedule_;
  std::uint64_t run_;
  double sigma_w_, channel_noise_sd_;  // sigma_W, 1/sqrt(SNR)
  RandomStream plant_, side_, channel_, scaling_;
  double x_, eta_ = 0;                        // X_t, eta_t (Scheme 5)
  double prediction_ = 0, eta_estimate_ = 0;  // Xhat_{t|t-1}, etahat_t
  // What sensor and controller both compute (behind P_{X_t}), and the controller's own
  // P_{t|t-1}; the two differ only where the controller filters with its posterior variance.
  SharedVariances shared_;
  double predicted_;
  double power_ = 0;  // sum of A_t^2
};

double LoopRun::stage_cost(double state, double eta, double control) const {
  const ControlSetup& setup = model_.setup();
  if (model_.traits().uses_reference) {
    switch (model_.shortcuts().tracking_cost) {
      case TrackingCost::augmented_state:  // z^T Q z with Q = q I
        return setup.q() * (state * state + eta * eta);
      case TrackingCost::tracking_error: {
        const double error = state - model_.reference();
        return setup.q() * error * error;
      }
      case TrackingCost::state_and_control:
        break;
    }
  }
  return setup.q() * state * state + setup.r() * control * control;
}

StepEstimate LoopRun::observe_and_decode(int t) {
  const double p_x = model_.sensor_power(shared_);
  double pz = model_.noise_power(predicted_, p_x);
  if (model_.shortcuts().decoder_si == DecoderSi::synthetic) {
    // rho_s X_t/sqrt(P_X) + sqrt(1 - rho_s^2) N(0, 1), rho_s^2 = 1 - P/P_X, is X_t plus this
    // noise.
    if (!(p_x > predicted_))
      throw outside_supported_range(
          "run " + std::to_string(run_) + " at t = " + std::to_string(t + 1) +
          ": the synthetic SI needs P_X > P_{t|t-1}, but P_X = " + format_number(p_x) +
          " and P_{t|t-1} = " + format_number(predicted_));
    pz = p_x * predicted_ / (p_x - predicted_);
  }
  const double noise = side_.normal();
  const double y = std::isinf(pz) ? 0.0 : x_ + std::sqrt(pz) * noise;
  const double channel_noise = channel_noise_sd_ * channel_.normal();
  try {
    return model_.estimate(x_, y, channel_noise, prediction_, predicted_, pz, p_x);
  } catch (const outside_supported_range& error) {
    // A controller that has lost track (its error many prediction deviations wide) meets
    // observations its prior calls impossible; say where, not only what.
    throw outside_supported_range(
        "run " + std::to_string(run_) + " lost track at t = " + std::to_string(t + 1) +
        ": X_t - Xhat_{t|t-1} = " + format_number(x_ - prediction_) +
        " against sqrt(P_{t|t-1}) = " + format_number(std::sqrt(predicted_)) +
        ", the closed loop diverges at this setting (" + error.what() + ")");
  }
}

double LoopRun::step(int t) {
  const StepEstimate decoded = observe_and_decode(t);
  power_ += decoded.channel_input * decoded.channel_input;
  const double shared_filtered = model_.shared_recursion_depends_on_draws()
                                     ? model_.closed_form_filtered_variance(shared_)
                                     : schedule_.filtered()[t];
  const double filtered =
      model_.filters_with_posterior_variance() ? decoded.variance : shared_filtered;
  const double control = -model_.gain(t).dot(Eigen::Vector2d(decoded.mean, eta_estimate_));
  const double cost = stage_cost(x_, eta_, control);
  // Plant, controller and the shared recursion move to t + 1.
  const double lambda = model_.setup().lambda(), reference = model_.reference();
  eta_ += reference - x_;
  x_ = lambda * x_ + sigma_w_ * plant_.normal() + control;
  eta_estimate_ += reference - decoded.mean;
  prediction_ = lambda * decoded.mean + control;
  model_.advance(shared_, shared_filtered, model_.assumption(t, scaling_));
  predicted_ = lambda * lambda * filtered + model_.setup().sigma_w2();
  return cost;
}

}  // namespace

double simulate_run(const LoopModel& model, const SdrSchedule& schedule, std::uint64_t run,
                    double* costs) {
  LoopRun loop(model, schedule, run);
  const int horizon = model.options().horizon;
  double total = 0;
  for (int t = 0; t < horizon; ++t) {
    total += loop.step(t);
    costs[t] = total / (t + 1);
  }
  costs[horizon - 1] += loop.terminal_cost() / horizon;
  return loop.power() / horizon;
}

}  // namespace modjscc::simulate
