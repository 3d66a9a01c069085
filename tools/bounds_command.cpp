#include "bounds_command.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "csv_document.hpp"
#include "modjscc/api/bounds_job.hpp"
#include "modjscc/core/setting.hpp"
#include "output.hpp"
#include "output_files.hpp"
#include "request_flags.hpp"
#include "sweep_output.hpp"

namespace modjscc::cli {
namespace {

struct BoundsFlags {
  api::BoundsRequest request;  ///< its control setup: the defaults the sweep's points start from
  api::ControlSweep sweep;
  SweepOutput output;
  bool json = false;
};

// "(x dB)" with `format` for x; a cost of 0 (q = 0 and |lambda| <= 1: nothing to control) has no
// level in dB and says so.
std::string in_db(double cost, const char* format) {
  if (!(cost > 0)) return "(no cost to control)";
  char text[64];
  std::snprintf(text, sizeof text, format, to_db(cost));
  return "(" + std::string(text) + " dB)";
}

std::string summary(const api::BoundsReport& b) {
  const auto& s = b.setup;
  std::ostringstream out;
  out.precision(10);
  out << "modjscc bounds: steady-state LQG cost over an AWGN channel with SI at the controller\n"
      << "  plant           lambda = " << s.lambda() << ", sigma_W^2 = " << s.sigma_w2()
      << ", SNR = " << to_db(s.snr()) << " dB, q = " << s.q() << ", r = " << s.r() << "\n"
      << "  SI              " << b.si.describe()
      << (b.si.is_correlation_model() ? " (fixed SI ratio, the authors' code)"
                                      : " (sensor noise: the SI ratio moves with P)")
      << "\n"
      << "  Riccati         S = " << b.riccati.S << ", L = " << b.riccati.L << "\n\n";
  char line[200];
  std::snprintf(line, sizeof line, "  %-34s %-12s %-12s %-12s %s\n", "scheme", "P", "rho",
                "SDR (dB)", "cost J");
  out << line;
  auto row = [&](const char* name, const SteadyState& state) {
    std::snprintf(line, sizeof line, "  %-34s %-12.8g %-12.8g %-12.8g %.10g %s\n", name, state.P,
                  state.rho, to_db(state.sdr), state.cost, in_db(state.cost, "%.4f").c_str());
    out << line;
  };
  row("Scheme 1, two-sided SI (benchmark)", b.two_sided);
  row("Scheme 2, linear", b.linear);
  row("Scheme 3, modulo", b.modulo.state);
  out << "\n  modulo encoder  " << to_string(b.modulo.representative)
      << ", alpha = " << b.modulo.alpha << ", beta = " << b.modulo.beta
      << ", Delta = " << b.modulo.delta << ", E[A^2] = " << b.modulo.power << "\n                  "
      << b.modulo.message;
  if (b.optimized)
    out << " (" << b.modulo.optimizations << " optimizations, coupling gap "
        << b.modulo.coupling_gap << ")";
  out << "\n\n  Theorem 2, no scheme can beat     J >= " << b.two_sided.cost << " "
      << in_db(b.two_sided.cost, "%.10g") << "\n"
      << "  Theorem 1, modulo, Gaussian error J  = " << b.modulo.state.cost << " "
      << in_db(b.modulo.state.cost, "%.10g") << ", linear " << b.linear.cost << " "
      << in_db(b.linear.cost, "%.10g") << "\n";
  return out.str();
}

void run_bounds(const BoundsFlags& flags) {
  if (writes_rows(flags.output, flags.sweep, flags.json, "json"))
    return write_rows(flags.output, api::run_bounds_sweep(flags.request, flags.sweep));
  api::BoundsRequest request = flags.request;
  request.control = flags.sweep.point(request.control, 0);
  const api::BoundsReport report = api::run_bounds(request);
  write_output_or_stdout(flags.output.out,
                         flags.json ? json_text(api::to_json(report)) + "\n" : summary(report));
}

}  // namespace

void run_default_bounds() {
  run_bounds(BoundsFlags{});
}

void add_bounds_command(CLI::App& app) {
  auto flags = std::make_shared<BoundsFlags>();
  CLI::App* command = app.add_subcommand(
      "bounds",
      "steady-state LQG costs: two-sided benchmark, linear and modulo schemes; Theorem 2 "
      "(impossibility) and Theorem 1 (achievable, coefficients optimized jointly with rho_inf "
      "unless given). Defaults: the paper's Fig. 3 setup");
  add_control_sweep_options(*command, flags->request.control, flags->sweep);
  add_coefficient_options(*command, flags->request.coefficients);
  command->add_flag("--json", flags->json, "print one JSON object instead of the summary");
  add_sweep_format_flag(*command, flags->output,
                        "one per point: the point's lambda, sigma_w2, sigma_z2 or "
                        "si_correlation, snr_db, q, r, then the --json fields, nested ones "
                        "flattened with '.' (two_sided.cost), and status (ok, or no-steady-state "
                        "or outside-supported-range with the fields empty)");
  add_file(*command, "out", flags->output.out, "write to FILE (atomically) instead of stdout");
  add_metadata_flag(*command, flags->output.metadata);
  command->callback([flags] { run_bounds(*flags); });
}

}  // namespace modjscc::cli
