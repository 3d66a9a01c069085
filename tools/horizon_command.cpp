#include "horizon_command.hpp"

#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "csv_document.hpp"
#include "gnuplot.hpp"
#include "modjscc/api/bounds_job.hpp"
#include "modjscc/api/horizon_job.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/setting.hpp"
#include "output.hpp"
#include "output_files.hpp"
#include "provenance.hpp"
#include "request_flags.hpp"
#include "sweep_output.hpp"

namespace modjscc::cli {
namespace {

struct HorizonFlags {
  api::HorizonRequest request;  ///< its control setup: the defaults the sweep's points start from
  api::ControlSweep sweep;
  SweepOutput output;
  std::string plot;
  std::optional<api::FigureFormat> format;
};

// Theorem 1's achievable steady-state level: the modulo scheme at its jointly optimized
// coefficients (the ones the fixed schedule uses), or nothing where there is no steady state.
std::optional<double> achievable_level(const api::HorizonRequest& request,
                                       const api::HorizonReport& report) {
  api::CoefficientRequest coefficients;
  coefficients.representative = request.representative;
  try {
    return api::modulo_steady_state(report.setup, report.si, coefficients).state.cost;
  } catch (const no_steady_state&) {
    return std::nullopt;
  }
}

// The three curves (costs from the CSV, in dB) and the steady-state levels J_inf as labelled
// horizontal lines in the curves' colours.
std::string script_body(const GnuplotFigure& figure, const api::HorizonReport& report,
                        std::optional<double> achievable) {
  const std::size_t points = report.costs.linear.size();
  std::ostringstream script;
  script.precision(17);
  script << "set title " << gnuplot_quoted(report.description) << " noenhanced\n"
         << "set xlabel 'horizon T (each point its own horizon-T problem, its terminal cost "
            "q X_{T+1}^2 included)' noenhanced\n"
         << "set ylabel 'expected average cost Jbar_T (dB)' noenhanced\nset grid\n"
         << "set key top right noenhanced opaque\n"
         << "set offsets 0, 0, graph 0.3, 0  # room above the curves for the key\n";
  const std::string data = figure.data_file();
  const char* columns[][3] = {{"2", "#000000", "Scheme 1, two-sided SI"},
                              {"3", "#1f77b4", "Scheme 2, linear"},
                              {"4", "#d62728", "Scheme 3, modulo"}};
  script << "plot ";
  for (std::size_t c = 0; c < 3; ++c)
    script << (c ? ", \\\n     \"\"" : data) << " using 1:(10*log10($" << columns[c][0]
           << ")) with linespoints lw 2 lc rgb '" << columns[c][1] << "' " << curve_style(c, points)
           << " title '" << columns[c][2] << "'";
  const std::pair<std::optional<double>, const char*> levels[] = {
      {report.two_sided ? std::optional<double>(report.two_sided->cost) : std::nullopt,
       "two-sided steady state J_inf (Theorem 2: no scheme does better)"},
      {report.linear ? std::optional<double>(report.linear->cost) : std::nullopt,
       "linear steady state J_inf"},
      {achievable, "modulo steady state J_inf (Theorem 1, Gaussian error)"}};
  for (std::size_t c = 0; c < 3; ++c)
    if (levels[c].first)
      script << ", \\\n     " << to_db(*levels[c].first) << " with lines dt (2,5) lw 1.5 lc rgb '"
             << columns[c][1] << "' title " << gnuplot_quoted(levels[c].second);
  script << "\n";
  return script.str();
}

void run_horizon(const HorizonFlags& flags) {
  if (writes_rows(flags.output, flags.sweep, !flags.plot.empty() || flags.format.has_value(),
                  flags.plot.empty() ? "plot_format" : "plot"))
    return write_rows(flags.output, api::run_horizon_sweep(flags.request, flags.sweep));
  api::HorizonRequest request = flags.request;
  request.control = flags.sweep.point(request.control, 0);
  request.validate();  // everything is checked before any work
  std::optional<GnuplotFigure> figure;
  if (!flags.plot.empty()) {
    if (request.control.costs_vanish())
      throw invalid_parameter("plot", flags.plot, "a picture of costs in dB",
                              "cannot be drawn: every cost is 0 (q = 0 and |lambda| <= 1), "
                              "which has no level in dB");
    figure.emplace("plot", flags.plot, flags.format);  // its data are the CSV: --out may be them
  } else if (flags.format) {
    throw conflicting_parameters(parameter_name("plot_format") + " needs " +
                                 parameter_name("plot") + ": it is the format of the picture");
  }
  const std::string& out = flags.output.out;
  if (!out.empty() && figure)
    figure->refuse_overlap("out", out, true);  // the same CSV may go to both
  CsvOutputs outputs(flags.output.metadata);
  const api::HorizonReport report = api::run_horizon(request);
  const optimize::HorizonCosts& costs = report.costs;
  CsvDocument csv{{"T", "two_sided_cost", "linear_cost", "modulo_cost"},
                  {provenance_line() + " | " + report.description}};
  for (std::size_t t = 0; t < costs.linear.size(); ++t)
    csv.rows += std::to_string(t + 1) + "," + number_text(costs.two_sided[t]) + "," +
                number_text(costs.linear[t]) + "," + number_text(costs.modulo[t]) + "\n";
  outputs.write(out, csv);
  if (figure)
    figure->draw(outputs.add(figure->data(), csv),
                 script_body(*figure, report, achievable_level(request, report)));
  outputs.finish();
}

}  // namespace

void add_horizon_command(CLI::App& app) {
  auto flags = std::make_shared<HorizonFlags>();
  api::HorizonRequest& request = flags->request;
  CLI::App* command = app.add_subcommand(
      "horizon",
      "finite-horizon expected average cost Jbar_T, T = 1..horizon, of Schemes 1-3 (the "
      "deterministic counterpart of the paper's Fig. 3), as CSV");
  add_control_sweep_options(*command, request.control, flags->sweep);
  add_representative_option(*command, request.representative);
  add_integer(*command, "horizon", request.horizon, 1, 20000, "largest horizon T, in [1, 20000]");
  add_choice<optimize::CoefficientSchedule>(
      *command, "schedule", request.schedule,
      "modulo coefficients: fixed (the steady-state optimum) or adaptive (re-optimized for each "
      "step's SI ratio)")
      ->default_str("fixed");
  add_sweep_format_flag(
      *command, flags->output,
      "one per point and T (long format): the point's lambda, sigma_w2, "
      "sigma_z2 or si_correlation, snr_db, q, r, then T, two_sided_cost, "
      "linear_cost, modulo_cost, two_sided_steady_cost, linear_steady_cost, status");
  add_file(*command, "out", flags->output.out,
           "write the CSV to FILE (atomically) instead of stdout");
  add_metadata_flag(*command, flags->output.metadata);
  add_file(*command, "plot", flags->plot,
           "draw the curves and the steady-state levels with gnuplot to a .png, .svg or .pdf "
           "picture, with its data (.csv) and gnuplot script (.gp) beside it");
  add_figure_format(*command, flags->format, false, "plot");
  command->callback([flags] { run_horizon(*flags); });
}

}  // namespace modjscc::cli
