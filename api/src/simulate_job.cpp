#include "modjscc/api/simulate_job.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "modjscc/api/choices.hpp"
#include "modjscc/api/text_input.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/optimize/steady_state.hpp"
#include "modjscc/quadrature/power.hpp"

namespace modjscc::api {
namespace {

using simulate::Scheme;
using simulate::SensorCode;

// " --scheme tracking with --encoder two-sided": what a refused option does not apply to.
std::string scheme_words(const SimulateRequest& r, const simulate::SchemeTraits& traits) {
  std::string words = parameter_name("scheme") + " " + choice_name(*r.scheme);
  if (traits.uses_code)
    words += " with " + parameter_name("encoder") + " " + choice_name(traits.code);
  return words;
}

// Refuses `given` when the scheme does not read it, rather than dropping it silently.
template <class T>
void require_read(const std::optional<T>& given, const char* name, bool read,
                  const SimulateRequest& r, const simulate::SchemeTraits& traits) {
  if (given && !read)
    throw conflicting_parameters(parameter_name(name) + " is not read by " +
                                 scheme_words(r, traits));
}

void require_read_options(const SimulateRequest& r) {
  if (r.encoder == SensorCode::two_sided && *r.scheme != Scheme::tracking)
    throw conflicting_parameters(parameter_name("encoder") +
                                 " two-sided is the tracking benchmark; for regulation use " +
                                 parameter_name("scheme") + " two-sided");
  const simulate::SchemeTraits traits =
      simulate::scheme_traits(*r.scheme, r.encoder.value_or(SensorCode::modulo));
  require_read(r.encoder, "encoder", traits.uses_code, r, traits);
  require_read(r.scaling, "scaling", traits.uses_scaling, r, traits);
  require_read(r.l_range, "l_range", traits.uses_scaling, r, traits);
  require_read(r.control_weight_range, "control_weight_range", traits.uses_scaling, r, traits);
  if (r.l_range && r.control_weight_range)
    throw conflicting_parameters(parameter_name("l_range") + " and " +
                                 parameter_name("control_weight_range") +
                                 " exclude each other: give the sensor's gain range one way");
  require_read(r.decoder_prior, "decoder_prior", traits.uses_decoder_prior, r, traits);
  require_read(r.px_recursion, "px_recursion", traits.uses_scaling, r, traits);
  require_read(r.reference, "reference", traits.uses_reference, r, traits);
  require_read(r.r_range, "r_range", traits.uses_reference_range, r, traits);
  require_read(r.mse_update, "mse_update", traits.uses_mse_update, r, traits);
  simulate::Shortcuts checked;
  apply_shortcuts(r.shortcuts, traits, scheme_words(r, traits), checked);
  if (r.coefficients.given() && !traits.uses_modulo_code)
    throw conflicting_parameters(parameter_name("alpha") + ", " + parameter_name("beta") + " and " +
                                 parameter_name("delta") + " set the modulo code, which " +
                                 scheme_words(r, traits) + " does not use");
}

// Scheme 5's stage cost, as a formula.
std::string tracking_cost_words(simulate::TrackingCost cost) {
  switch (cost) {
    case simulate::TrackingCost::augmented_state:
      return "q X_t^2 + q eta_t^2 (the state part, Q = q I)";
    case simulate::TrackingCost::tracking_error:
      return "q (X_t - R_t)^2";
    case simulate::TrackingCost::state_and_control:
      break;
  }
  return "q X_t^2 + r U_t^2";
}

std::string number17(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

}  // namespace

void SimulateRequest::validate() const {
  if (!scheme) throw missing_parameter(parameter_name("scheme") + " is required");
  control.validate();
  coefficients.validate();
  require_read_options(*this);
  const SensorCode code = encoder.value_or(SensorCode::modulo);
  if (simulate::scheme_traits(*scheme, code).uses_modulo_code && !coefficients.given())
    require_optimizable(control);  // the coefficients are optimized
  if (l_range) require_factor_range("l_range", *l_range);
  if (control_weight_range) require_factor_range("control_weight_range", *control_weight_range);
  if (r_range) require_factor_range("r_range", *r_range);
  if (reference) require_finite("reference", *reference);
  require_in_range("runs", runs, 2, 1L << 24);
  require_in_range("horizon", horizon, 1, 100000);
  if (shard) simulate::check_shard(*shard, runs);
  if (target_stderr) {
    require_positive("target_stderr", *target_stderr);
    if (shard)
      throw conflicting_parameters(parameter_name("target_stderr") +
                                   " decides when the whole job stops: it does not go with " +
                                   parameter_name("shard"));
  }
}

ModuloEncoder optimal_encoder(const ControlSetup& setup, const SiModel& si,
                              Representative representative) {
  optimize::EncoderSearchOptions search;
  search.representative = representative;
  return optimize::optimal_modulo_steady_state(setup, si, search).encoder();
}

SimulationPlan plan_simulation(const SimulateRequest& request) {
  request.validate();
  SimulationPlan plan{request.control.setup(), request.control.si(), {}};
  simulate::SimulationOptions& o = plan.options;
  o.scheme = *request.scheme;
  o.code = request.encoder.value_or(SensorCode::modulo);
  o.scaling = request.scaling.value_or(o.scaling);
  o.gain_range = request.l_range.value_or(o.gain_range);
  o.control_weight_range = request.control_weight_range;
  o.reference = request.reference.value_or(o.reference);
  o.reference_range = request.r_range.value_or(o.reference_range);
  o.mse_update = request.mse_update.value_or(o.mse_update);
  o.decoder_prior = request.decoder_prior.value_or(o.decoder_prior);
  o.px_recursion = request.px_recursion.value_or(o.px_recursion);
  const simulate::SchemeTraits traits = simulate::scheme_traits(o);
  apply_shortcuts(request.shortcuts, traits, scheme_words(request, traits), o.shortcuts);
  o.runs = static_cast<int>(request.runs);
  o.horizon = static_cast<int>(request.horizon);
  o.seed = request.seed;
  o.target_stderr = request.target_stderr;
  o.shard = request.shard.value_or(Shard{});
  o.encoder = request.coefficients.encoder();
  if (!o.encoder && simulate::scheme_traits(o).uses_modulo_code)
    o.encoder = optimal_encoder(plan.setup, plan.si, request.coefficients.representative);
  return plan;
}

std::string describe(const SimulationPlan& plan) {
  const ControlSetup& setup = plan.setup;
  const simulate::SimulationOptions& options = plan.options;
  std::ostringstream out;
  out.precision(6);
  out << "scheme " << to_string(options.scheme) << " | lambda = " << setup.lambda()
      << ", sigma_W^2 = " << setup.sigma_w2() << ", SNR = " << to_db(setup.snr())
      << " dB, q = " << setup.q() << ", r = " << setup.r() << ", " << plan.si.describe();
  const simulate::SchemeTraits traits = simulate::scheme_traits(options);
  if (traits.uses_code) out << " | code " << choice_name(options.code);
  if (traits.uses_scaling) {
    out << ", " << (options.scaling == simulate::Scaling::worst_case ? "worst-case" : "randomized")
        << " scaling, ";
    if (options.control_weight_range)
      out << "L'_t: the LQR gains of r' in [" << options.control_weight_range->low << ", "
          << options.control_weight_range->high << "]";
    else
      out << "L_t in [" << options.gain_range.low << ", " << options.gain_range.high << "] L_t";
    if (options.scheme == Scheme::tracking)
      out << ", R_t = " << options.reference << " in [" << options.reference_range.low << ", "
          << options.reference_range.high << "] R_t";
    if (options.px_recursion != simulate::PxRecursion::compound)
      out << ", P_X: " << choice_name(options.px_recursion);
    if (options.decoder_prior == simulate::DecoderPrior::state_power)
      out << ", the authors' decoder prior N(0, P_X)";
  }
  if (options.encoder) {
    out.precision(10);
    out << " | " << to_string(options.encoder->representative())
        << " encoder alpha = " << options.encoder->alpha() << ", beta = " << options.encoder->beta()
        << ", Delta = " << options.encoder->delta()
        << ", E[A^2] = " << quadrature::encoder_power(*options.encoder);
    out.precision(6);
  }
  if (options.scheme == Scheme::tracking)
    out << " | cost " << tracking_cost_words(options.shortcuts.tracking_cost);
  if (options.shortcuts.any())
    out << " | the authors' shortcuts: " << describe_shortcuts(options.shortcuts);
  if (options.scheme == Scheme::modulo &&
      options.mse_update == simulate::MseUpdate::linear_minus_1db)
    out << " | P_{t|t}: the authors' shortcut, linear MSE times 10^(-1/20) (0.5 dB)";
  out << " | runs " << options.runs;
  if (options.target_stderr)
    out << " at most, until the stderr of Jbar_T <= " << *options.target_stderr
        << " (checked every " << simulate::target_check_runs << ")";
  out << ", horizon " << options.horizon << ", seed " << options.seed;
  return out.str();
}

std::string signature(const SimulationPlan& plan) {
  const ControlSetup& setup = plan.setup;
  const simulate::SimulationOptions& o = plan.options;
  std::string text = to_string(o.scheme) + " code " + std::to_string(static_cast<int>(o.code)) +
                     " scaling " + std::to_string(static_cast<int>(o.scaling)) + " mse " +
                     std::to_string(static_cast<int>(o.mse_update)) + " prior " +
                     std::to_string(static_cast<int>(o.decoder_prior));
  for (double value : {setup.lambda(), setup.sigma_w2(), setup.snr(), setup.q(), setup.r(),
                       plan.si.parameter(), o.gain_range.low, o.gain_range.high, o.reference,
                       o.reference_range.low, o.reference_range.high})
    text += " " + number17(value);
  text += plan.si.is_correlation_model() ? " correlation" : " sensor-noise";
  if (o.px_recursion != simulate::PxRecursion::compound)  // older journals keep their signature
    text += " px " + choice_name(o.px_recursion);
  if (o.shortcuts.any()) text += " shortcuts " + describe_shortcuts(o.shortcuts);
  if (o.control_weight_range)  // only then, so that older journals keep their signature
    text += " weights " + number17(o.control_weight_range->low) + " " +
            number17(o.control_weight_range->high);
  if (o.encoder)
    text += " encoder " + number17(o.encoder->alpha()) + " " + number17(o.encoder->beta()) + " " +
            number17(o.encoder->delta()) + " " + to_string(o.encoder->representative());
  if (o.target_stderr) text += " target " + number17(*o.target_stderr);  // only then: as before
  return text + " runs " + std::to_string(o.runs) + " horizon " + std::to_string(o.horizon) +
         " seed " + std::to_string(o.seed);
}

namespace {

// Runs `simulate` (simulate_closed_loop or simulate_share) on the plan with the hooks.
template <class Simulate>
auto run_plan(SimulationPlan& plan, const SimulationHooks& hooks, Simulate simulate) {
  plan.options.progress = hooks.progress;
  plan.options.checkpoint = hooks.checkpoint;
  plan.options.resume = hooks.resume;
  try {
    auto result = simulate(plan.setup, plan.si, plan.options);
    plan.options.progress = nullptr;
    plan.options.checkpoint = nullptr;
    plan.options.resume.reset();
    return result;
  } catch (const invalid_parameter& error) {
    // The request was validated: a value refused inside the loop (a variance or a state grown
    // to inf or NaN) is the numerics' limit, not a parameter the user gave.
    throw outside_supported_range("simulate: the closed loop left the numerics' range (" +
                                  std::string(error.what()) + "): outside the supported range");
  }
}

}  // namespace

SimulateReport run_simulation(SimulationPlan plan, const SimulationHooks& hooks) {
  if (!plan.options.shard.whole())
    throw std::logic_error("run_simulation: the plan is a share; run_simulation_share runs it");
  simulate::SimulationResult result = run_plan(plan, hooks, simulate::simulate_closed_loop);
  SimulateReport report{std::move(plan), std::move(result)};
  require_finite_report(to_json(report, Detail::full), "simulate");
  return report;
}

std::vector<simulate::RunSummary> run_simulation_share(SimulationPlan plan,
                                                       const SimulationHooks& hooks) {
  return run_plan(plan, hooks, simulate::simulate_share);
}

Json to_json(const SimulateReport& report, Detail detail) {
  const simulate::SimulationOptions& o = report.plan.options;
  const simulate::SimulationResult& r = report.result;
  const bool full = detail == Detail::full;
  Json out = {{"scheme", to_string(o.scheme)}, {"runs", r.runs}, {"horizon", o.horizon}};
  if (o.target_stderr) {
    out["max_runs"] = o.runs;
    out["target_stderr"] = *o.target_stderr;
    out["target_met"] = r.target_met;
  }
  if (full) {
    std::vector<long> t(r.cost_mean.size());
    for (std::size_t k = 0; k < t.size(); ++k) t[k] = static_cast<long>(k + 1);
    out["t"] = t;
    out["cost_mean"] = r.cost_mean;
    out["cost_stderr"] = r.cost_stderr;
    out["predicted_cost"] = r.predicted_cost.empty() ? Json(nullptr) : Json(r.predicted_cost);
  } else {
    out["cost_mean"] = r.cost_mean.back();
    out["cost_stderr"] = r.cost_stderr.back();
    out["predicted_cost"] =
        r.predicted_cost.empty() ? Json(nullptr) : Json(r.predicted_cost.back());
  }
  out["prediction"] = r.prediction;
  out["channel_power"] = r.channel_power;
  out["channel_power_stderr"] = r.channel_power_stderr;
  out["seed"] = o.seed;
  if (full) out["si_model"] = report.plan.si.describe();
  if (simulate::scheme_traits(o).uses_scaling) {
    const simulate::GainRange range =
        simulate::sensor_gain_range(report.plan.setup, report.plan.si, o, 1);
    out["gain_range"] = {range.worst(0), range.other(0)};
    if (o.scheme == Scheme::tracking) out["gain_range_eta"] = {range.worst(1), range.other(1)};
  }
  if (o.encoder) {
    out["alpha"] = o.encoder->alpha();
    out["beta"] = o.encoder->beta();
    out["delta"] = o.encoder->delta();
    out["representative"] = to_string(o.encoder->representative());
  }
  return out;
}

}  // namespace modjscc::api
