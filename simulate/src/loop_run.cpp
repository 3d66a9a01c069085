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
        scaling_(model.options().seed, run, Stream::scaling),
        x_(sigma_w_ * plant_.normal()),  // X_1 = W_0
        shared_(model.setup().sigma_w2()),
        predicted_(model.setup().sigma_w2()) {}

  // Step t + 1 (t from 0): returns its stage cost and adds A_t^2 to the run's power.
  double step(int t);
  // The terminal cost at X_{T+1}.
  double terminal_cost() const { return stage_cost(x_, 0.0); }
  double power() const { return power_; }

 private:
  StepEstimate observe_and_decode(int t);
  double stage_cost(double state, double control) const;

  const LoopModel& model_;
  const SdrSchedule& schedule_;
  std::uint64_t run_;
  double sigma_w_, channel_noise_sd_;  // sigma_W, 1/sqrt(SNR)
  RandomStream plant_, side_, channel_, scaling_;
  double x_;                                  // X_t
  double prediction_ = 0, eta_estimate_ = 0;  // Xhat_{t|t-1}, etahat_t
  // What sensor and controller both compute (behind P_{X_t}), and the controller's own
  // P_{t|t-1}; the two differ only where the controller filters with its posterior variance.
  SharedVariances shared_;
  double predicted_;
  double power_ = 0;  // sum of A_t^2
};

double LoopRun::stage_cost(double state, double control) const {
  const ControlSetup& setup = model_.setup();
  if (model_.traits().uses_reference) {
    const double error = state - model_.reference();
    return setup.q() * error * error;
  }
  return setup.q() * state * state + setup.r() * control * control;
}

StepEstimate LoopRun::observe_and_decode(int t) {
  const double pz = model_.noise_power(predicted_);
  const double y = x_ + std::sqrt(pz) * side_.normal();
  const double channel_noise = channel_noise_sd_ * channel_.normal();
  try {
    return model_.estimate(x_, y, channel_noise, prediction_, predicted_, pz,
                           shared_.power.state_power());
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
      model_.traits().filters_with_posterior_variance ? decoded.variance : shared_filtered;
  const double control = -model_.gain(t).dot(Eigen::Vector2d(decoded.mean, eta_estimate_));
  const double cost = stage_cost(x_, control);
  // Plant, controller and the shared recursion move to t + 1.
  const double lambda = model_.setup().lambda(), reference = model_.reference();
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
