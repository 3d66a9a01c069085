#include "modjscc/simulate/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <utility>

#include "loop_model.hpp"
#include "loop_run.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/simulate/expected_cost.hpp"
#include "run_accumulator.hpp"
#include "sdr_schedule.hpp"

namespace modjscc::simulate {
namespace {

constexpr int max_runs = 1 << 24;
constexpr int max_horizon = 100000;
// Runs are simulated in parallel batches within a summary block whose Jbar_t rows fit in about
// 128 MB.
constexpr long batch_values = 1L << 24;

// The code the sensor runs: Schemes 1-3 fix it, Schemes 4-5 take the options'.
SensorCode sensor_code(Scheme scheme, SensorCode code) {
  switch (scheme) {
    case Scheme::two_sided:
      return SensorCode::two_sided;
    case Scheme::linear:
      return SensorCode::linear;
    case Scheme::modulo:
      return SensorCode::modulo;
    case Scheme::uncertain:
      if (code == SensorCode::two_sided)
        throw conflicting_parameters(
            parameter_name("encoder") + " = 'two-sided' does not fit " + parameter_name("scheme") +
            " = 'uncertain': Scheme 4 takes modulo or linear (the two-sided sensor is Scheme 1, "
            "'two-sided', or the benchmark of Scheme 5, 'tracking')");
      return code;
    case Scheme::tracking:
      return code;
  }
  return code;
}

// A range of factors [low, high]: invalid_parameter unless 0 < low <= high, both finite.
void validate_factor_range(const std::string& name, const FactorRange& range) {
  if (std::isfinite(range.low) && std::isfinite(range.high) && range.low > 0 &&
      range.low <= range.high)
    return;
  throw invalid_parameter(name, format_number(range.low) + "," + format_number(range.high),
                          "0 < LOW <= HIGH, finite",
                          "is not a range LOW,HIGH of finite factors with 0 < LOW <= HIGH");
}

// The shortcuts' numbers in range, and each where its code can take it.
void validate(const Shortcuts& s, const SchemeTraits& traits) {
  for (auto [name, factor] : {std::pair{"linear_mse_factor", s.linear_mse_factor},
                              std::pair{"power_factor", s.power_factor}})
    if (!(factor > 0 && factor <= 100)) throw invalid_parameter(name, factor, "(0, 100]");
  if (s.decoder_si == DecoderSi::synthetic && !(traits.uses_modulo_code && traits.uses_scaling))
    throw conflicting_parameters(parameter_name("decoder_si") +
                                 " synthetic is the modulo decoder's of Schemes 4-5 only");
  if (s.decoder_si == DecoderSi::none && traits.code == SensorCode::modulo)
    throw conflicting_parameters(parameter_name("decoder_si") +
                                 " none is for the linear and two-sided codes: the modulo code "
                                 "cannot be decoded without SI");
}

void validate(const SimulationOptions& options) {
  validate(options.shortcuts, scheme_traits(options));
  require_in_range("runs", options.runs, 2, max_runs);
  require_in_range("horizon", options.horizon, 1, max_horizon);
  if (scheme_traits(options).uses_modulo_code && !options.encoder)
    throw missing_parameter(parameter_name("alpha") + ", " + parameter_name("beta") + ", " +
                            parameter_name("delta") + " are required by the modulo code");
  validate_factor_range("gain_range", options.gain_range);
  if (options.control_weight_range)
    validate_factor_range("control_weight_range", *options.control_weight_range);
  validate_factor_range("reference_range", options.reference_range);
  require_finite("reference", options.reference);
  check_shard(options.shard, options.runs);
  if (options.target_stderr) {
    require_positive("target_stderr", *options.target_stderr);
    if (!options.shard.whole())
      throw conflicting_parameters(parameter_name("target_stderr") + " stops the whole job: it " +
                                   "does not go with " + parameter_name("shard"));
  }
}

// Where the Kalman recursion gives the expected cost, what that prediction is; else "".
std::string prediction_kind(const SimulationOptions& o, const SchemeTraits& traits) {
  switch (o.scheme) {
    case Scheme::two_sided:
    case Scheme::linear:
      return "exact expected cost (jointly Gaussian, linear scheme)";
    case Scheme::modulo:
      return o.mse_update == MseUpdate::sdr
                 ? "Theorem 1's Gaussian approximation: P_{t|t} = P_{t|t-1}/SDR"
                 : "the authors' recursion: the linear scheme's P_{t|t} times 10^(-1/20) (0.5 dB)";
    case Scheme::uncertain:
      if (traits.code == SensorCode::linear && o.scaling == Scaling::worst_case &&
          o.decoder_prior == DecoderPrior::prediction)
        return "exact expected cost (linear code, worst-case scaling)";
      return "";
    case Scheme::tracking:
      return "";
  }
  return "";
}

// The deterministic Jbar_t along the schedule, or why there is none.
void predict(const LoopModel& model, const SdrSchedule& schedule, SimulationResult& result) {
  const SimulationOptions& options = model.options();
  result.prediction = prediction_kind(options, model.traits());
  if (options.shortcuts.any()) {
    result.prediction = "none: the authors' shortcuts are on";
    return;
  }
  if (result.prediction.empty()) {
    result.prediction = options.scheme == Scheme::tracking
                            ? "none: Scheme 5 has no closed-form cost"
                            : "none: the decoder is not the exact Kalman filter here";
    return;
  }
  std::vector<double> gains(static_cast<std::size_t>(options.horizon));
  for (int t = 0; t < options.horizon; ++t) gains[t] = model.gain(t)(0);
  result.predicted_cost =
      expected_running_cost(model.setup(), gains, schedule.predicted(), schedule.filtered());
}

// The share's runs from the accumulator's on, in parallel batches within each summary block,
// summed in run order, with the callbacks after each batch.
void simulate_runs(const LoopModel& model, const SdrSchedule& schedule, RunAccumulator& sum) {
  const SimulationOptions& options = model.options();
  const int horizon = options.horizon;
  const long batch = std::clamp<long>(batch_values / horizon, 1, summary_block_runs);
  std::vector<double> rows(static_cast<std::size_t>(batch * horizon));
  std::vector<double> powers(static_cast<std::size_t>(batch));
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(batch));
  while (sum.runs_done() < sum.share_runs()) {
    if (options.target_stderr && sum.target_reached(*options.target_stderr)) break;
    const long first = sum.runs_done();
    long count = std::min(batch, sum.runs_left_in_block());
    if (options.target_stderr)  // batches end at every check
      count = std::min(count, target_check_runs - first % target_check_runs);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < count; ++i) {
      try {
        powers[i] = simulate_run(model, schedule, sum.run_at(first + i), &rows[i * horizon]);
        errors[i] = nullptr;
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
    for (long i = 0; i < count; ++i) {
      if (errors[i]) std::rethrow_exception(errors[i]);
      sum.add(&rows[i * horizon], powers[i]);
    }
    if (options.checkpoint) options.checkpoint(sum.checkpoint());
    if (options.progress) options.progress(sum.runs_done(), sum.share_runs());
  }
}

}  // namespace

bool Shortcuts::any() const {
  return first_state != FirstState::plant_noise || si_noise != SiNoise::prediction ||
         linear_mse_factor != 1 || modulo_mse != ModuloMse::posterior || power_factor != 1 ||
         reference_at_sensor != ReferenceAtSensor::range || decoder_si != DecoderSi::real ||
         tracking_cost != TrackingCost::augmented_state || eta_start != EtaStart::reference ||
         draw != Draw::per_run;
}

SchemeTraits scheme_traits(Scheme scheme, SensorCode code) {
  SchemeTraits traits;
  traits.code = sensor_code(scheme, code);
  traits.uses_code = scheme == Scheme::uncertain || scheme == Scheme::tracking;
  traits.sends_innovation = !traits.uses_code || traits.code == SensorCode::two_sided;
  traits.uses_modulo_code = traits.code == SensorCode::modulo;
  traits.uses_scaling = !traits.sends_innovation;
  traits.uses_reference = scheme == Scheme::tracking;
  traits.uses_reference_range = traits.uses_reference && traits.uses_scaling;
  traits.uses_mse_update = scheme == Scheme::modulo;
  traits.uses_decoder_prior = !traits.sends_innovation;
  traits.filters_with_posterior_variance = traits.uses_modulo_code && !traits.sends_innovation;
  return traits;
}

SchemeTraits scheme_traits(const SimulationOptions& options) {
  return scheme_traits(options.scheme, options.code);
}

std::string to_string(Scheme scheme) {
  switch (scheme) {
    case Scheme::two_sided:
      return "two-sided";
    case Scheme::linear:
      return "linear";
    case Scheme::modulo:
      return "modulo";
    case Scheme::uncertain:
      return "uncertain";
    case Scheme::tracking:
      return "tracking";
  }
  return "";
}

GainRange sensor_gain_range(const ControlSetup& setup, const SiModel& si,
                            const SimulationOptions& options, int t) {
  validate(options);
  require_in_range("t", t, 1, options.horizon);
  return LoopModel(setup, si, options).gain_range(t - 1);
}

SimulationResult simulate_closed_loop(const ControlSetup& setup, const SiModel& si,
                                      const SimulationOptions& options) {
  validate(options);
  if (!options.shard.whole())
    throw invalid_parameter("shard", options.shard.name(), "1/1 (simulate_share runs a share)",
                            "is a share of the job");
  RunAccumulator sum(options.runs, options.horizon, options.shard, false, options.resume);
  const LoopModel model(setup, si, options);
  const SdrSchedule schedule(model);
  SimulationResult result;
  predict(model, schedule, result);
  simulate_runs(model, schedule, sum);
  sum.fill(result);
  if (options.target_stderr)
    result.target_met = result.cost_stderr.back() <= *options.target_stderr;
  return result;
}

}  // namespace modjscc::simulate

namespace modjscc::simulate {

std::vector<RunSummary> simulate_share(const ControlSetup& setup, const SiModel& si,
                                       const SimulationOptions& options) {
  validate(options);
  RunAccumulator sum(options.runs, options.horizon, options.shard, true, options.resume);
  const LoopModel model(setup, si, options);
  const SdrSchedule schedule(model);
  simulate_runs(model, schedule, sum);
  return sum.checkpoint().blocks;
}

SimulationCheckpoint merge_shares(long runs, int horizon, const std::vector<RunSummary>& blocks) {
  require_in_range("runs", runs, 2, max_runs);
  require_in_range("horizon", horizon, 1, max_horizon);
  if (static_cast<long>(blocks.size()) != block_count(runs))
    throw invalid_parameter("blocks.size", static_cast<double>(blocks.size()),
                            "{" + std::to_string(block_count(runs)) + "}");
  SimulationCheckpoint complete;
  complete.folded = complete.current = empty_summary(horizon);
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const RunSummary& block = blocks[b];
    if (block.runs != block_runs(runs, static_cast<long>(b)) ||
        block.mean.size() != static_cast<std::size_t>(horizon) ||
        block.squares.size() != static_cast<std::size_t>(horizon))
      throw invalid_parameter("blocks[" + std::to_string(b) + "].runs",
                              static_cast<double>(block.runs),
                              "{" + std::to_string(block_runs(runs, static_cast<long>(b))) +
                                  "} with the job's horizon");
    complete.folded.append(block);
  }
  return complete;
}

}  // namespace modjscc::simulate
