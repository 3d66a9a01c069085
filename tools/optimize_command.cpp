#include "optimize_command.hpp"

#include <iostream>
#include <memory>
#include <sstream>

#include "modjscc/api/optimize_job.hpp"
#include "modjscc/core/closed_forms.hpp"
#include "output.hpp"
#include "output_files.hpp"
#include "request_flags.hpp"

namespace modjscc::cli {
namespace {

struct OptimizeFlags {
  api::OptimizeRequest request;
  bool json = false;
};

std::string summary(const api::OptimizeReport& report, bool si_from_correlation) {
  const Setting& setting = report.setting;
  const optimize::EncoderSearchResult& r = report.result;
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
  return out.str();
}

void run_optimize(const OptimizeFlags& flags) {
  const api::OptimizeReport report = api::run_optimize(flags.request);
  write_stdout((flags.json ? json17(api::to_json(report)) + "\n"
                           : summary(report, flags.request.setting.si_from_correlation())));
  if (report.result.status == optimize::SearchStatus::failed)
    throw std::runtime_error("the search failed: " + report.result.message);
}

}  // namespace

void add_optimize_command(CLI::App& app) {
  auto flags = std::make_shared<OptimizeFlags>();
  CLI::App* command = app.add_subcommand(
      "optimize",
      "the modulo encoder (alpha, beta, Delta) of highest SDR under E[A^2] <= 1, with the "
      "exact MMSE decoder (global search, then local polish)");
  add_setting_options(*command, flags->request.setting);
  add_representative_option(*command, flags->request.representative);
  command->add_flag("--json", flags->json, "print one JSON object instead of the summary");
  command->callback([flags] { run_optimize(*flags); });
}

}  // namespace modjscc::cli
