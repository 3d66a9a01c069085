#include "optimize_command.hpp"

#include <iostream>
#include <memory>
#include <sstream>

#include "modjscc/core/closed_forms.hpp"
#include "setting_flags.hpp"

namespace modjscc::cli {

Record optimum_fields(const optimize::EncoderSearchResult& result) {
  return {{"representative", to_string(result.representative)},
          {"alpha", result.alpha},
          {"beta", result.beta},
          {"delta", result.delta},
          {"power", result.power},
          {"sdr", result.sdr},
          {"sdr_db", to_db(result.sdr)}};
}

Record optimize_record(const Setting& setting, const optimize::EncoderSearchResult& result) {
  Record record{{"snr_db", to_db(setting.snr())}, {"px", setting.px()}, {"pz", setting.pz()}};
  const Record optimum = optimum_fields(result);
  record.insert(record.end(), optimum.begin(), optimum.end());
  record.insert(record.end(), {{"sdr_linear", sdr_linear(setting)},
                               {"sdr_two_sided", sdr_two_sided(setting)},
                               {"evaluations", result.evaluations},
                               {"status", to_string(result.status)}});
  return record;
}

namespace {

struct OptimizeFlags {
  SettingFlags setting;
  std::string representative = "lattice";
  bool json = false;
};

void print_summary(const Setting& setting, const optimize::EncoderSearchResult& r,
                   bool si_from_correlation) {
  std::ostringstream out;
  out.precision(10);
  const double linear = sdr_linear(setting), two_sided = sdr_two_sided(setting);
  out << "modjscc optimize: best modulo encoder under E[A^2] <= 1, MMSE decoder E[X|B,Y]\n"
      << "  setting         SNR = " << to_db(setting.snr()) << " dB, P_X = " << setting.px()
      << ", P_Z = " << setting.pz() << (si_from_correlation ? " (from --si-correlation)" : "")
      << ", P_X/P_Z = " << to_db(setting.px() / setting.pz()) << " dB\n"
      << "  optimum         " << to_string(r.representative)
      << " representative, alpha = " << r.alpha << ", beta = " << r.beta << ", Delta = " << r.delta
      << "\n"
      << "  power E[A^2]    " << r.power << "\n"
      << "  SDR             " << r.sdr << "  (" << to_db(r.sdr)
      << " dB), error <= " << r.sdr_error_estimate << "\n"
      << "  linear scheme   " << linear << "  (" << to_db(linear) << " dB): gain "
      << to_db(r.sdr / linear) << " dB\n"
      << "  two-sided bound " << two_sided << "  (" << to_db(two_sided) << " dB): gap "
      << to_db(two_sided / r.sdr) << " dB\n"
      << "  search          " << to_string(r.status) << " (" << r.message << "), " << r.evaluations
      << " SDR evaluations, " << r.seconds << " s\n";
  std::cout << out.str();
}

void run_optimize(const OptimizeFlags& flags) {
  const Setting setting = flags.setting.setting();
  optimize::EncoderSearchOptions options;
  options.representative = parse_representative(flags.representative);
  const auto result = optimize::optimize_encoder(setting, options);
  if (flags.json)
    std::cout << to_json(optimize_record(setting, result)) << "\n";
  else
    print_summary(setting, result, flags.setting.si_from_correlation());
  if (result.status == optimize::SearchStatus::failed)
    throw std::runtime_error("the search failed: " + result.message);
}

}  // namespace

void add_optimize_command(CLI::App& app) {
  auto flags = std::make_shared<OptimizeFlags>();
  CLI::App* command = app.add_subcommand(
      "optimize",
      "the modulo encoder (alpha, beta, Delta) of highest SDR under E[A^2] <= 1, with the "
      "exact MMSE decoder (global search, then local polish)");
  add_setting_options(*command, flags->setting);
  add_representative_option(*command, flags->representative);
  command->add_flag("--json", flags->json, "print one JSON object instead of the summary");
  command->callback([flags] {
    flags->setting.require_given();
    run_optimize(*flags);
  });
}

}  // namespace modjscc::cli
