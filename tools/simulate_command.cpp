#include "simulate_command.hpp"

#include <cstdint>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "coefficient_flags.hpp"
#include "control_flags.hpp"
#include "modjscc/core/setting.hpp"
#include "modjscc/optimize/steady_state.hpp"
#include "modjscc/quadrature/power.hpp"
#include "output.hpp"
#include "progress.hpp"
#include "provenance.hpp"
#include "setting_flags.hpp"
#include "simulation_journal.hpp"
#include "version.hpp"

namespace modjscc::cli {
namespace {

struct SimulateFlags {
  ControlFlags control;
  CoefficientFlags coefficients;
  std::string scheme, scaling = "worst", encoder = "modulo", mse_update = "sdr",
                      decoder_prior = "prediction";
  std::string l_range = "1/3,3", r_range = "1/3,3";
  double reference = 10;
  int runs = 1024, horizon = 100;
  std::uint64_t seed = 1;
  std::string out;
  bool json = false, quiet = false;
};

bool uses_modulo_code(const simulate::SimulationOptions& options) {
  return options.scheme == simulate::Scheme::modulo ||
         ((options.scheme == simulate::Scheme::uncertain ||
           options.scheme == simulate::Scheme::tracking) &&
          options.code == simulate::SensorCode::modulo);
}

simulate::SimulationOptions simulation_options(const SimulateFlags& flags) {
  simulate::SimulationOptions options;
  options.scheme = simulate::parse_scheme(flags.scheme);
  options.code = flags.encoder == "linear"      ? simulate::SensorCode::linear
                 : flags.encoder == "two-sided" ? simulate::SensorCode::two_sided
                                                : simulate::SensorCode::modulo;
  if (options.code == simulate::SensorCode::two_sided &&
      options.scheme != simulate::Scheme::tracking)
    throw std::invalid_argument(
        "--encoder two-sided is the tracking benchmark; for regulation "
        "use --scheme two-sided");
  options.scaling =
      flags.scaling == "random" ? simulate::Scaling::randomized : simulate::Scaling::worst_case;
  options.gain_range = simulate::parse_factor_range("--l-range", flags.l_range);
  options.reference_range = simulate::parse_factor_range("--r-range", flags.r_range);
  options.reference = require_finite("reference", flags.reference);
  options.mse_update = flags.mse_update == "authors" ? simulate::MseUpdate::linear_minus_1db
                                                     : simulate::MseUpdate::sdr;
  options.decoder_prior = flags.decoder_prior == "authors" ? simulate::DecoderPrior::state_power
                                                           : simulate::DecoderPrior::prediction;
  if (flags.runs < 2 || flags.runs > (1 << 24))
    throw std::invalid_argument("--runs = " + std::to_string(flags.runs) +
                                " is outside the valid range [2, 16777216]");
  if (flags.horizon < 1 || flags.horizon > 100000)
    throw std::invalid_argument("--horizon = " + std::to_string(flags.horizon) +
                                " is outside the valid range [1, 100000]");
  options.runs = flags.runs;
  options.horizon = flags.horizon;
  options.seed = flags.seed;
  return options;
}

// Every input of the job, exactly: a journal resumes only the job that wrote it.
std::string job_signature(const ControlSetup& setup, const SiModel& si,
                          const simulate::SimulationOptions& o) {
  std::string text = to_string(o.scheme) + " code " + std::to_string(static_cast<int>(o.code)) +
                     " scaling " + std::to_string(static_cast<int>(o.scaling)) + " mse " +
                     std::to_string(static_cast<int>(o.mse_update)) + " prior " +
                     std::to_string(static_cast<int>(o.decoder_prior));
  for (double value : {setup.lambda(), setup.sigma_w2(), setup.snr(), setup.q(), setup.r(),
                       si.parameter(), o.gain_range.low, o.gain_range.high, o.reference,
                       o.reference_range.low, o.reference_range.high})
    text += " " + number17(value);
  text += si.fixed_ratio() ? " correlation" : " sensor-noise";
  if (o.encoder)
    text += " encoder " + number17(o.encoder->alpha()) + " " + number17(o.encoder->beta()) + " " +
            number17(o.encoder->delta()) + " " + to_string(o.encoder->representative());
  return text + " runs " + std::to_string(o.runs) + " horizon " + std::to_string(o.horizon) +
         " seed " + std::to_string(o.seed);
}

void run_simulate(const SimulateFlags& flags) {
  const ControlSetup setup = flags.control.setup();
  const SiModel si = flags.control.si();
  simulate::SimulationOptions options = simulation_options(flags);
  const Representative representative = parse_representative(flags.control.representative);
  options.encoder = given_encoder(flags.coefficients, representative);
  if (options.encoder && !uses_modulo_code(options))
    throw std::invalid_argument("--alpha, --beta and --delta set the modulo code, which --scheme " +
                                flags.scheme + " --encoder " + flags.encoder + " does not use");
  if (!options.encoder && uses_modulo_code(options))
    options.encoder = optimal_encoder(setup, si, representative);

  // With --out, a checkpoint beside it after every block of runs: a killed job resumes.
  std::optional<SimulationJournal> journal;
  if (!flags.out.empty()) {
    journal.emplace(flags.out + ".partial", "modjscc simulate journal | " + version_line() + " | " +
                                                job_signature(setup, si, options));
    options.resume = journal->load(options.horizon);
    options.checkpoint = [&](const simulate::SimulationCheckpoint& state) {
      if (state.runs_done < options.runs) journal->save(state);
    };
  }
  Progress progress(static_cast<std::size_t>(options.runs),
                    options.resume ? static_cast<std::size_t>(options.resume->runs_done) : 0,
                    flags.quiet);
  options.progress = [&](long done, long) { progress.advance_to(static_cast<std::size_t>(done)); };
  const simulate::SimulationResult result = simulate::simulate_closed_loop(setup, si, options);
  progress.finish();

  const std::size_t last = result.cost_mean.size() - 1;
  std::string text;
  if (flags.json) {
    nlohmann::ordered_json out = {
        {"scheme", to_string(options.scheme)},
        {"runs", options.runs},
        {"horizon", options.horizon},
        {"cost_mean", result.cost_mean[last]},
        {"cost_stderr", result.cost_stderr[last]},
        {"predicted_cost", result.predicted_cost.empty()
                               ? nlohmann::ordered_json(nullptr)
                               : nlohmann::ordered_json(result.predicted_cost[last])},
        {"prediction", result.prediction},
        {"channel_power", result.channel_power},
        {"seed", options.seed}};
    if (options.encoder) {
      out["alpha"] = options.encoder->alpha();
      out["beta"] = options.encoder->beta();
      out["delta"] = options.encoder->delta();
      out["representative"] = to_string(options.encoder->representative());
    }
    text = out.dump() + "\n";
  } else {
    text = "# " + provenance_line() + "\n# " + describe_simulation(setup, si, options) +
           " | channel power " + number17(result.channel_power) +
           " | predicted_cost: " + result.prediction + "\nt,cost_mean,cost_stderr,predicted_cost\n";
    for (std::size_t t = 0; t <= last; ++t)
      text += std::to_string(t + 1) + "," + number17(result.cost_mean[t]) + "," +
              number17(result.cost_stderr[t]) + "," +
              (result.predicted_cost.empty() ? "" : number17(result.predicted_cost[t])) + "\n";
  }
  if (flags.out.empty()) {
    std::cout << text;
  } else {
    write_file_atomically(flags.out, text);
    journal->remove();
  }
}

}  // namespace

ModuloEncoder optimal_encoder(const ControlSetup& setup, const SiModel& si,
                              Representative representative) {
  optimize::EncoderSearchOptions search;
  search.representative = representative;
  const optimize::ModuloSteadyState steady =
      optimize::optimal_modulo_steady_state(setup, si, search);
  return ModuloEncoder(steady.alpha, steady.beta, steady.delta, steady.representative);
}

std::string describe_simulation(const ControlSetup& setup, const SiModel& si,
                                const simulate::SimulationOptions& options) {
  std::ostringstream out;
  out.precision(6);
  out << "scheme " << to_string(options.scheme) << " | lambda = " << setup.lambda()
      << ", sigma_W^2 = " << setup.sigma_w2() << ", SNR = " << to_db(setup.snr())
      << " dB, q = " << setup.q() << ", r = " << setup.r() << ", " << si.describe();
  if (options.scheme == simulate::Scheme::uncertain ||
      options.scheme == simulate::Scheme::tracking) {
    out << " | code "
        << (options.code == simulate::SensorCode::modulo   ? "modulo"
            : options.code == simulate::SensorCode::linear ? "linear"
                                                           : "two-sided")
        << ", " << (options.scaling == simulate::Scaling::worst_case ? "worst-case" : "randomized")
        << " scaling, L_t in [" << options.gain_range.low << ", " << options.gain_range.high
        << "] L_t";
    if (options.scheme == simulate::Scheme::tracking)
      out << ", R_t = " << options.reference << " in [" << options.reference_range.low << ", "
          << options.reference_range.high << "] R_t";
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
  if (options.scheme == simulate::Scheme::modulo &&
      options.mse_update == simulate::MseUpdate::linear_minus_1db)
    out << " | P_{t|t}: the authors' shortcut, linear MSE lowered by 1 dB";
  out << " | runs " << options.runs << ", horizon " << options.horizon << ", seed " << options.seed;
  return out.str();
}

void add_simulate_command(CLI::App& app) {
  auto flags = std::make_shared<SimulateFlags>();
  CLI::App* command = app.add_subcommand(
      "simulate",
      "closed-loop Monte Carlo of Schemes 1-5: the running average cost Jbar_t over independent "
      "runs with its standard error and, where one exists, the deterministic prediction (CSV: "
      "t,cost_mean,cost_stderr,predicted_cost)");
  command
      ->add_option("--scheme", flags->scheme,
                   "two-sided (Scheme 1), linear (2), modulo (3), uncertain (4: no control "
                   "knowledge at the sensor), tracking (5: integral action, unknown reference)")
      ->required()
      ->check(CLI::IsMember({"two-sided", "linear", "modulo", "uncertain", "tracking"}));
  add_control_options(*command, flags->control);
  add_coefficient_options(*command, flags->coefficients);
  command
      ->add_option("--encoder", flags->encoder,
                   "Schemes 4-5: modulo, its linear counterpart, or (tracking only) the two-sided "
                   "benchmark")
      ->check(CLI::IsMember({"modulo", "linear", "two-sided"}))
      ->capture_default_str();
  command
      ->add_option("--scaling", flags->scaling,
                   "Schemes 4-5: worst (L_t = L_min, R_t = R_max) or random (uniform draws)")
      ->check(CLI::IsMember({"worst", "random"}))
      ->capture_default_str();
  command
      ->add_option("--l-range", flags->l_range,
                   "Schemes 4-5: the sensor's range of L_t, as factors LOW,HIGH of the true L_t")
      ->capture_default_str();
  command->add_option("--reference", flags->reference, "Scheme 5: the reference R_t")
      ->capture_default_str();
  command
      ->add_option("--r-range", flags->r_range,
                   "Scheme 5: the sensor's range of R_t, as factors LOW,HIGH of R_t")
      ->capture_default_str();
  command
      ->add_option("--mse-update", flags->mse_update,
                   "Scheme 3's P_{t|t}: sdr (the scheme as stated) or authors (the linear MSE "
                   "lowered by 1 dB, as the authors' code did)")
      ->check(CLI::IsMember({"sdr", "authors"}))
      ->capture_default_str();
  command
      ->add_option("--decoder-prior", flags->decoder_prior,
                   "Schemes 4-5: prediction (N(Xhat_{t|t-1}, P_{t|t-1}), the scheme as stated) "
                   "or authors (N(0, P_X), ignoring the prediction, as the authors' code did)")
      ->check(CLI::IsMember({"prediction", "authors"}))
      ->capture_default_str();
  command->add_option("--runs", flags->runs, "independent runs R, in [2, 16777216]")
      ->capture_default_str();
  command->add_option("--horizon", flags->horizon, "horizon T, in [1, 100000]")
      ->capture_default_str();
  command->add_option("--seed", flags->seed, "seed of all random streams")->capture_default_str();
  command->add_option("--out", flags->out, "write to FILE (atomically) instead of stdout");
  command->add_flag("--json", flags->json,
                    "one JSON object for t = T (keys scheme, runs, horizon, cost_mean, "
                    "cost_stderr, predicted_cost, ...) instead of the CSV");
  command->add_flag("--quiet", flags->quiet, "no progress bar on stderr");
  command->callback([flags] {
    try {
      run_simulate(*flags);
    } catch (const invalid_parameter& error) {
      rethrow_as_flag(error);
    }
  });
}

}  // namespace modjscc::cli
