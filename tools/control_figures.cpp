#include "control_figures.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "gnuplot.hpp"
#include "modjscc/api/control_figures.hpp"
#include "modjscc/core/setting.hpp"
#include "output.hpp"
#include "output_files.hpp"
#include "progress.hpp"
#include "provenance.hpp"
#include "request_flags.hpp"

namespace modjscc::cli {
namespace {

struct FigureFlags {
  api::ControlFigureRequest request;
  std::string out = ".";
  bool quiet = false;
};

std::string csv_text(const api::ControlFigureReport& report, const api::FigurePanel& panel) {
  std::string csv = "# " + provenance_line() + "\n# " + panel.title + "\n# runs " +
                    std::to_string(report.runs) + ", horizon " + std::to_string(report.horizon) +
                    ", seed 1 for every curve (common random numbers)\n";
  for (const api::FigureCurve& curve : panel.curves)
    csv += "# " + curve.column + ": " + curve.title + " | " + api::describe(curve.report.plan) +
           " | " + api::power_text(curve.report.result) + "\n";
  for (const std::string& line : panel.findings) csv += "# " + line + "\n";
  csv += "t";
  for (const api::FigureCurve& curve : panel.curves) {
    csv += "," + curve.column + "_mean," + curve.column + "_stderr";
    if (!curve.report.result.predicted_cost.empty()) csv += "," + curve.column + "_predicted";
  }
  csv += "\n";
  for (long t = 0; t < report.horizon; ++t) {
    csv += std::to_string(t + 1);
    for (const api::FigureCurve& curve : panel.curves) {
      const simulate::SimulationResult& r = curve.report.result;
      csv += "," + number17(r.cost_mean[t]) + "," + number17(r.cost_stderr[t]);
      if (!r.predicted_cost.empty()) csv += "," + number17(r.predicted_cost[t]);
    }
    csv += "\n";
  }
  return csv;
}

void draw(const GnuplotPicture& picture, const api::FigurePanel& panel) {
  static const char* colors[] = {"#000000", "#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                 "#ff7f0e", "#8c564b", "#e377c2", "#17becf", "#7f7f7f"};
  std::ostringstream script;
  script.precision(10);
  std::string wrapped = panel.title;  // one line per clause
  for (std::size_t at = wrapped.find("; "); at != std::string::npos; at = wrapped.find("; "))
    wrapped.replace(at, 2, "\n");
  script << picture.preamble() << "set title " << gnuplot_quoted(wrapped) << " noenhanced\n"
         << "set xlabel 't'\nset ylabel 'average cost Jbar_t (dB)' noenhanced\nset grid\n"
         << "set key below noenhanced\n";
  for (std::size_t i = 0; i < panel.curves.size(); ++i) {
    script << "$c" << i << " << EOD\n";
    const auto& mean = panel.curves[i].report.result.cost_mean;
    for (std::size_t t = 0; t < mean.size(); ++t) script << t + 1 << ' ' << to_db(mean[t]) << '\n';
    script << "EOD\n";
  }
  script << "plot ";
  for (std::size_t i = 0; i < panel.curves.size(); ++i)
    script << (i ? ", \\\n     " : "") << "$c" << i << " using 1:2 with lines lw 2 "
           << (panel.curves[i].dashed ? "dt 2 " : "") << "lc rgb '" << colors[i % 10] << "' title "
           << gnuplot_quoted(panel.curves[i].title);
  script << "\n";
  picture.draw(script.str());
}

void print_summary(const api::ControlFigureReport& report, const api::FigurePanel& panel,
                   const std::string& stem) {
  std::cout << report.info.name << " (" << panel.si.describe()
            << "), Jbar_T at T = " << report.horizon << ", " << report.runs << " runs:\n";
  for (const api::FigureCurve& curve : panel.curves)
    std::cout << "  " << curve.column
              << std::string(26 - std::min<std::size_t>(25, curve.column.size()), ' ')
              << api::level_text(curve.report.result) << ", "
              << api::power_text(curve.report.result) << "\n";
  for (const std::string& line : panel.findings) std::cout << "  " << line << "\n";
  std::cout << "  wrote " << stem << ".csv and " << stem << ".png\n";
}

void run_figure(const FigureFlags& flags) {
  flags.request.validate();  // everything is checked before any work
  check_output_folder("out", flags.out);
  auto stem_of = [&](const api::FigurePanel& panel) {
    return (std::filesystem::path(flags.out) / panel.stem).string();
  };
  std::optional<Progress> progress;
  const api::ControlFigureReport report =
      api::run_control_figure(flags.request, [&](std::size_t, std::size_t done, std::size_t total) {
        if (!progress) progress.emplace(total, 0, flags.quiet);
        progress->step();
        if (done == total) {
          progress->finish();
          progress.reset();
        }
      });
  std::filesystem::create_directories(flags.out);
  for (const api::FigurePanel& panel : report.panels) {
    const std::string stem = stem_of(panel);
    write_output(stem + ".csv", csv_text(report, panel));
    draw(GnuplotPicture("out", stem + ".png"), panel);
    print_summary(report, panel, stem);
  }
}

}  // namespace

void add_control_figure_commands(CLI::App& reproduce) {
  for (const api::ControlFigureInfo& figure : api::control_figures()) {
    auto flags = std::make_shared<FigureFlags>();
    flags->request.figure = figure.figure;
    CLI::App* command = reproduce.add_subcommand(
        figure.name, figure.caption +
                         ". Closed-loop Monte Carlo with SI model (b), rho_c = 0.9 (as the "
                         "authors computed it) and with model (a) at the caption's sigma_Z^2, "
                         "plus the project's optimized coefficients; CSV and PNG");
    add_text(*command, "out", flags->out, "folder for the CSV and PNG files");
    add_integer(*command, "runs", flags->request.runs, 2, 1L << 24,
                "independent runs, in [2, 16777216]");
    add_integer(*command, "horizon", flags->request.horizon, 1, 100000,
                "horizon T, in [1, 100000]");
    command->add_flag("--quiet", flags->quiet, "no progress bar on stderr");
    command->callback([flags] { run_figure(*flags); });
  }
}

}  // namespace modjscc::cli
