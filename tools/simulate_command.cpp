#include "simulate_command.hpp"

#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "csv_document.hpp"
#include "modjscc/api/simulate_job.hpp"
#include "modjscc/api/text_input.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "output.hpp"
#include "output_files.hpp"
#include "progress.hpp"
#include "provenance.hpp"
#include "request_flags.hpp"
#include "simulation_journal.hpp"
#include "simulation_parts.hpp"
#include "version.hpp"

namespace modjscc::cli {
namespace {

struct SimulateFlags {
  api::SimulateRequest request;
  std::string out, metadata;
  ProgressOptions progress;
  bool json = false;
  /// From `merge`: the job's every run, summed in (nothing is simulated), and the job's
  /// signature the arguments must give.
  std::optional<simulate::SimulationCheckpoint> complete;
  std::string merged_signature;
};

// " | target stderr E met after R runs (stderr S)", or "" without a target.
std::string target_clause(const api::SimulateReport& report) {
  const simulate::SimulationResult& result = report.result;
  const std::optional<double>& target = report.plan.options.target_stderr;
  if (!target) return "";
  return " | target stderr " + number_text(*target) + (result.target_met ? " met" : " not met") +
         " after " + std::to_string(result.runs) + " of at most " +
         std::to_string(report.plan.options.runs) + " runs (stderr of Jbar_T " +
         number_text(result.cost_stderr.back()) + ")";
}

CsvDocument csv_document(const api::SimulateReport& report) {
  const simulate::SimulationResult& result = report.result;
  CsvDocument csv{
      {"t", "cost_mean", "cost_stderr", "predicted_cost"},
      {provenance_line(), api::describe(report.plan) + " | channel power " +
                              number_text(result.channel_power) +
                              " | predicted_cost: " + result.prediction + target_clause(report)}};
  for (std::size_t t = 0; t < result.cost_mean.size(); ++t)
    csv.rows += std::to_string(t + 1) + "," + number_text(result.cost_mean[t]) + "," +
                number_text(result.cost_stderr[t]) + "," +
                (result.predicted_cost.empty() ? "" : number_text(result.predicted_cost[t])) + "\n";
  return csv;
}

void run_simulate(const SimulateFlags& flags) {
  flags.request.validate();  // everything is checked before any work
  if (!flags.out.empty()) check_output_file("out", flags.out);
  if (flags.request.shard && flags.out.empty())
    throw missing_parameter(parameter_name("out") + " is required with " + parameter_name("shard") +
                            " (the part goes there)");
  CsvOutputs outputs(flags.metadata);
  const api::SimulationPlan plan = api::plan_simulation(flags.request);
  const simulate::SimulationOptions& options = plan.options;
  api::SimulationHooks hooks;
  // With --out, a checkpoint beside it after every batch of runs: a killed job resumes.
  std::optional<SimulationJournal> journal;
  if (flags.complete) {
    if (api::signature(plan) != flags.merged_signature)
      throw std::invalid_argument(
          "merge: the parts' arguments give another job with this version (" +
          api::signature(plan) + "): merge them with the version that wrote them");
    hooks.resume = flags.complete;
  } else if (!journal_path(flags.out).empty()) {
    const std::string share = flags.request.shard ? " | shard " + options.shard.name() : "";
    journal.emplace(journal_path(flags.out), "modjscc simulate journal | " + version_line() +
                                                 " | " + api::signature(plan) + share);
    hooks.resume = journal->load(options.horizon);
    hooks.checkpoint = [&](const simulate::SimulationCheckpoint& state) { journal->save(state); };
  }
  Progress progress(static_cast<std::size_t>(simulate::share_runs(options.runs, options.shard)),
                    hooks.resume ? static_cast<std::size_t>(hooks.resume->runs_done()) : 0,
                    flags.complete ? ProgressOptions{true} : flags.progress, "simulate", "runs");
  hooks.progress = [&](long done, long) { progress.advance_to(static_cast<std::size_t>(done)); };

  std::string text;
  try {
    if (flags.request.shard) {
      const std::vector<simulate::RunSummary> blocks = api::run_simulation_share(plan, hooks);
      text = simulation_part_text(job_arguments(), api::signature(plan), options.runs,
                                  options.horizon, options.shard, blocks);
    } else {
      const api::SimulateReport report = api::run_simulation(plan, hooks);
      text = flags.json ? json_text(api::to_json(report)) + "\n"
                        : outputs.add(flags.out, csv_document(report));
    }
  } catch (const std::domain_error&) {
    // Outside the supported range (a cost that overflows): a rerun fails the same way, so the
    // journal has nothing to resume. Other failures keep it.
    if (journal) journal->remove();
    throw;
  }
  progress.finish();
  if (flags.out.empty()) {
    write_stdout(text);
  } else {
    write_output(flags.out, text);
    if (journal) journal->remove();
  }
  outputs.finish();
}

// A LOW,HIGH flag; `shown_default` is what help prints as its default ("" for none).
template <class Target>
void add_range(CLI::App& command, const std::string& field, Target& target, const std::string& help,
               const std::string& shown_default = "1/3,3") {
  CLI::Option* option =
      add_parsed(command, field, target, api::parse_factor_range, help)->type_name("LOW,HIGH");
  if (!shown_default.empty()) option->default_str(shown_default);
}

// One flag per authors' shortcut (api::shortcut_switches()), its value kept as typed for the
// request layer to check.
void add_shortcut_flags(CLI::App& command, api::ShortcutValues& values) {
  for (const api::ShortcutSwitch& s : api::shortcut_switches()) {
    std::string words;
    for (const std::string& word : s.words) words += (words.empty() ? "" : "|") + word;
    command
        .add_option_function<std::string>(
            flag_of(s.name),
            [&values, name = s.name](const std::string& text) { values[name] = text; },
            "the authors' shortcut (their Figs. 4-5 code): " + s.help)
        ->type_name(words.empty() ? "FACTOR" : words)
        ->default_str(s.stated)
        ->group("The authors' shortcuts (Figs. 4-5; defaults: the schemes as stated)");
  }
}

void add_simulate_command(CLI::App& app, std::shared_ptr<SimulateFlags> flags) {
  api::SimulateRequest& request = flags->request;
  CLI::App* command = app.add_subcommand(
      "simulate",
      "closed-loop Monte Carlo of Schemes 1-5: the running average cost Jbar_t over independent "
      "runs with its standard error and, where one exists, the deterministic prediction (CSV: "
      "t,cost_mean,cost_stderr,predicted_cost)");
  add_choice<simulate::Scheme>(*command, "scheme", request.scheme,
                               "two-sided (Scheme 1), linear (2), modulo (3), uncertain (4: no "
                               "control knowledge at the sensor), tracking (5: integral action, "
                               "unknown reference); required");
  add_control_options(*command, request.control);
  add_coefficient_options(*command, request.coefficients);
  add_choice<simulate::SensorCode>(*command, "encoder", request.encoder,
                                   "Schemes 4-5: modulo, its linear counterpart, or (tracking "
                                   "only) the two-sided benchmark")
      ->default_str("modulo");
  add_choice<simulate::Scaling>(
      *command, "scaling", request.scaling,
      "Schemes 4-5: worst (L_t = L_min, R_t = R_max) or random (uniform draws)")
      ->default_str("worst");
  add_range(*command, "l_range", request.l_range,
            "Schemes 4-5: the sensor's range of L_t, as factors LOW,HIGH of the true L_t");
  add_range(*command, "control_weight_range", request.control_weight_range,
            "Schemes 4-5, instead of --l-range: the sensor's gains lie between the LQR gains of "
            "the control weights r' = HIGH (the worst case) and r' = LOW, as the authors' code "
            "for Figs. 4-5 derived them (e.g. 1.6667,15 for r' in [q/3, 3q])",
            "");
  add_number(*command, "reference", request.reference, "Scheme 5: the reference R_t")
      ->default_str("10");
  add_range(*command, "r_range", request.r_range,
            "Scheme 5: the sensor's range of R_t, as factors LOW,HIGH of R_t");
  add_choice<simulate::MseUpdate>(
      *command, "mse_update", request.mse_update,
      "Scheme 3's P_{t|t}: sdr (the scheme as stated) or authors "
      "(the linear MSE times 10^(-1/20), i.e. lowered by 0.5 dB, as the "
      "authors' code did)")
      ->default_str("sdr");
  add_choice<simulate::DecoderPrior>(
      *command, "decoder_prior", request.decoder_prior,
      "Schemes 4-5: prediction (N(Xhat_{t|t-1}, P_{t|t-1}), the scheme as stated) or authors "
      "(N(0, P_X), ignoring the prediction, as the authors' code did)")
      ->default_str("prediction");
  add_choice<simulate::PxRecursion>(
      *command, "px_recursion", request.px_recursion,
      "Schemes 4-5: the P_X the sensor scales by: compound (the paper's recursion read "
      "literally, from its own previous P_X), current-step (the assumed gain for this step only, "
      "from the true past) or oracle (the true E[X_t^2]: a benchmark no sensor has)")
      ->default_str("compound");
  add_shortcut_flags(*command, request.shortcuts);
  add_integer(*command, "runs", request.runs, 2, 1L << 24,
              "independent runs R, in [2, 16777216] (with --target-stderr: the most runs)");
  add_number(*command, "target_stderr", request.target_stderr,
             "stop once the standard error of Jbar_T is at most this (> 0), checked every " +
                 std::to_string(simulate::target_check_runs) +
                 " runs in run order (so the same runs for any threads; stopped after R runs, "
                 "its numbers are those of --runs R); reported in the CSV note and --json "
                 "(runs, max_runs, target_stderr, target_met); not with --shard");
  add_integer(*command, "horizon", request.horizon, 1, 100000, "horizon T, in [1, 100000]");
  add_parsed(*command, "seed", request.seed, api::parse_unsigned, "seed of all random streams")
      ->type_name("INT")
      ->default_str("1");
  add_file(*command, "out", flags->out, "write to FILE (atomically) instead of stdout");
  add_metadata_flag(*command, flags->metadata);
  add_parsed(*command, "shard", request.shard, api::parse_shard,
             "simulate only share K of N of the runs (blocks of " +
                 std::to_string(simulate::summary_block_runs) +
                 " runs, block b is share b mod N + 1's; N at most the blocks) and write it to "
                 "--out as a part for `modjscc merge`; 1 <= K <= N")
      ->type_name("K/N");
  command->add_flag("--json", flags->json,
                    "one JSON object for t = T (keys scheme, runs, horizon, cost_mean, "
                    "cost_stderr, predicted_cost, ...) instead of the CSV");
  add_progress_flags(*command, flags->progress);
  command->callback([flags] { run_simulate(*flags); });
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  add_simulate_command(app, std::make_shared<SimulateFlags>());
}

void write_merged_simulation(const MergedSimulation& merged, const std::string& out) {
  auto flags = std::make_shared<SimulateFlags>();
  flags->complete = merged.complete;
  flags->merged_signature = merged.signature;
  CLI::App app;
  add_simulate_command(app, flags);
  record_command_line(merged.arguments);  // the merged file's provenance
  flags->out = out;  // the parts' arguments hold no --out (merge_simulation_parts checks)
  std::vector<std::string> arguments(merged.arguments.rbegin(), merged.arguments.rend());
  try {
    app.parse(arguments);  // CLI11 takes them last first; the callback is run_simulate
  } catch (const CLI::ParseError& error) {
    throw std::invalid_argument("merge: the parts' arguments no longer parse (" +
                                std::string(error.what()) + "): merge them with their version");
  }
}

}  // namespace modjscc::cli
