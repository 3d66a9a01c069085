#include "control_figures.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "csv_document.hpp"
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
  std::string out = ".", metadata;
  ProgressOptions progress;
  bool json = false;
  std::optional<api::FigureFormat> format;
};

// Runs and horizon of a panel's curves (all alike), 0 when none was drawn.
std::pair<long, long> runs_and_horizon(const api::FigurePanel& panel) {
  if (panel.curves.empty()) return {0, 0};
  const simulate::SimulationOptions& o = panel.curves.front().report.plan.options;
  return {o.runs, o.horizon};
}

CsvDocument csv_document(const api::FigurePanel& panel) {
  const auto [runs, horizon] = runs_and_horizon(panel);
  CsvDocument csv{{"t"},
                  {provenance_line(), panel.title,
                   "runs " + std::to_string(runs) + ", horizon " + std::to_string(horizon) +
                       ", seed 1 for every curve (common random numbers)"}};
  for (const api::FigureCurve& curve : panel.curves) {
    csv.notes.push_back(curve.column + ": " + curve.title + " | " +
                        api::describe(curve.report.plan) + " | " +
                        api::power_text(curve.report.result));
    csv.columns.push_back(curve.column + "_mean");
    csv.columns.push_back(curve.column + "_stderr");
    if (!curve.report.result.predicted_cost.empty())
      csv.columns.push_back(curve.column + "_predicted");
  }
  for (const std::string& line : panel.findings) csv.notes.push_back(line);
  if (!panel.verdict.empty()) csv.notes.push_back("verdict: " + panel.verdict);
  for (long t = 0; t < horizon; ++t) {
    csv.rows += std::to_string(t + 1);
    for (const api::FigureCurve& curve : panel.curves) {
      const simulate::SimulationResult& r = curve.report.result;
      csv.rows += "," + number_text(r.cost_mean[t]) + "," + number_text(r.cost_stderr[t]);
      if (!r.predicted_cost.empty()) csv.rows += "," + number_text(r.predicted_cost[t]);
    }
    csv.rows += "\n";
  }
  return csv;
}

// The colour of a curve by its code: the two-sided benchmark, the linear code, the modulo code
// (the optimized coefficients apart).
const char* color_of(const std::string& column) {
  if (column.rfind("two_sided", 0) == 0) return "#7b3294";
  if (column.rfind("linear", 0) == 0) return "#1f78b4";
  if (column == "modulo_optimized") return "#33a02c";
  return "#e6550d";
}

// Breaks a title at ", " into lines of at most `width` characters.
std::string wrapped(const std::string& text, std::size_t width = 95) {
  std::string out, line;
  std::size_t from = 0;
  while (from < text.size()) {
    std::size_t to = text.find(", ", from);
    const std::string piece = text.substr(from, to == std::string::npos ? to : to + 2 - from);
    if (!line.empty() && line.size() + piece.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += piece;
    from = to == std::string::npos ? text.size() : to + 2;
  }
  return out + line;
}

// Each curve's legend entry, saying where it lies under an earlier one (within 0.02 dB at every
// step: closer than the line width).
std::vector<std::string> legend_titles(const api::FigurePanel& panel) {
  std::vector<std::vector<double>> db;
  std::vector<std::string> columns;
  std::vector<double> t;
  for (const api::FigureCurve& curve : panel.curves) {
    db.emplace_back();
    for (double cost : curve.report.result.cost_mean) db.back().push_back(to_db(cost));
    columns.push_back("under " + curve.column);
  }
  for (std::size_t k = 0; !db.empty() && k < db.front().size(); ++k) t.push_back(k + 1.0);
  const std::vector<std::string> notes = coincidence_notes(t, db, columns, "t", "", false);
  std::vector<std::string> titles;
  for (std::size_t i = 0; i < panel.curves.size(); ++i) {
    std::string title = panel.curves[i].title + notes[i];
    if (api::over_power(panel.curves[i].report.result)) title += " [E[A²] > 1]";
    titles.push_back(title);
  }
  return titles;
}

// What the panel's curves average: the cost's name for the y axis and its terminal term at
// T + 1 (Scheme 5 reports the cost Shortcuts::tracking_cost names; the curves of a panel agree).
struct CostWords {
  std::string axis, terminal;
};
CostWords cost_words(const api::FigurePanel& panel) {
  for (const api::FigureCurve& curve : panel.curves) {
    const simulate::SimulationOptions& o = curve.report.plan.options;
    if (o.scheme != simulate::Scheme::tracking) continue;
    if (o.shortcuts.tracking_cost == simulate::TrackingCost::augmented_state)
      return {"average state cost J̄_t of q X² + q η² (dB)", "q X_{T+1}² + q η_{T+1}²"};
    if (o.shortcuts.tracking_cost == simulate::TrackingCost::tracking_error)
      return {"average tracking cost J̄_t of q (X - R)² (dB)", "q (X_{T+1} - R)²"};
  }
  return {"average cost J̄_t (dB)", "q X_{T+1}²"};
}

// The y range of the curves after their first 5% of steps (the levels, not the start-up: a
// loop started at X_1 = 0 begins tens of dB below its level).
std::pair<double, double> level_range(const api::FigurePanel& panel) {
  double low = 1e300, high = -1e300;
  for (const api::FigureCurve& curve : panel.curves) {
    const auto& mean = curve.report.result.cost_mean;
    for (std::size_t t = mean.size() / 20; t < mean.size(); ++t) {
      low = std::min(low, to_db(mean[t]));
      high = std::max(high, to_db(mean[t]));
    }
  }
  const double margin = std::max(0.1 * (high - low), 0.05);
  return {low - margin, high + margin};
}

// The curves from the CSV (t, then per curve its mean, standard error and, for some, the
// prediction): each mean in dB as a line with its dash pattern and markers over its 95% band,
// mean +- 1.96 standard errors (floored at a thousandth of the mean for the logarithm).
std::string script_body(const GnuplotFigure& figure, const api::FigurePanel& panel) {
  std::ostringstream script;
  script.precision(10);
  const auto [runs, horizon] = runs_and_horizon(panel);
  if (!panel.curves.empty()) {
    const auto [low, high] = level_range(panel);
    script << "set yrange [" << low << ":" << high << "]\n";
  }
  const std::string title =
      wrapped(panel.title) + (panel.verdict.empty() ? "" : "\n" + wrapped(panel.verdict));
  const CostWords cost = cost_words(panel);
  script << "set title " << gnuplot_quoted(title) << " noenhanced\n"
         << "set xlabel 't'\nset ylabel " << gnuplot_quoted(cost.axis) << " noenhanced\nset grid\n"
         << "set key below maxcols 1 noenhanced title 'shaded: 95% bands, mean ± 1.96 standard "
            "errors ("
         << runs << " runs)'\n"
         << "set style fill transparent solid 0.18 noborder\n"
         << "set xrange [1:" << horizon + std::max(1L, horizon / 50) << "]\n"
         << "db(x) = 10*log10(x)\nmax(a, b) = a > b ? a : b\n";
  if (horizon > 1)  // the running average takes the terminal cost at its last step
    script << "set arrow from " << horizon << ", graph 0 to " << horizon
           << ", graph 1 nohead front dt (4,4) lw 1.5 lc rgb '#555555'\n"
           << "set label "
           << gnuplot_quoted("t = T: the terminal cost " + cost.terminal +
                             " enters J̄_T here (the last step)")
           << " at " << horizon
           << ", graph 0.03 right offset -1,0 noenhanced textcolor rgb '#555555'\n";
  std::vector<int> mean_column;
  int column = 2;
  for (const api::FigureCurve& curve : panel.curves) {
    mean_column.push_back(column);
    column += curve.report.result.predicted_cost.empty() ? 2 : 3;
  }
  const std::vector<std::string> titles = legend_titles(panel);
  const std::string data = figure.data_file();
  script << "plot ";
  // The bands first, then the lines: worst case (and shortcuts) dashed.
  for (std::size_t i = 0; i < panel.curves.size(); ++i) {
    const int m = mean_column[i], se = m + 1;
    script << (i ? ", \\\n     \"\"" : data) << " using 1:(db(max($" << m << " - 1.96*$" << se
           << ", $" << m << "/1000))):(db($" << m << " + 1.96*$" << se
           << ")) with filledcurves lc rgb '" << color_of(panel.curves[i].column) << "' notitle";
  }
  for (std::size_t i = 0; i < panel.curves.size(); ++i)
    script << ", \\\n     \"\" using 1:(db($" << mean_column[i] << ")) with linespoints lw 2 "
           << curve_style(i, static_cast<std::size_t>(horizon), !panel.curves[i].dashed)
           << " lc rgb '" << color_of(panel.curves[i].column) << "' title "
           << gnuplot_quoted(titles[i]);
  script << "\n";
  return script.str();
}

void print_summary(const api::FigurePanel& panel, const GnuplotFigure& figure) {
  const auto [runs, horizon] = runs_and_horizon(panel);
  std::cout << panel.stem << " (" << panel.si.describe() << "), Jbar_T at T = " << horizon << ", "
            << runs << " runs:\n";
  for (const api::FigureCurve& curve : panel.curves)
    std::cout << "  " << curve.column
              << std::string(26 - std::min<std::size_t>(25, curve.column.size()), ' ')
              << api::level_text(curve.report.result) << ", "
              << api::power_text(curve.report.result) << "\n";
  for (const std::string& line : panel.findings) std::cout << "  " << line << "\n";
  if (!panel.verdict.empty()) std::cout << "  verdict: " << panel.verdict << "\n";
  std::cout << "  wrote " << figure.picture() << ", " << figure.data() << " and " << figure.script()
            << "\n";
}

void run_figure(const FigureFlags& flags) {
  flags.request.validate();  // everything is checked before any work
  check_output_folder("out", flags.out);
  CsvOutputs outputs(flags.metadata);
  const api::FigureFormat format = flags.format.value_or(api::FigureFormat::png);
  std::optional<Progress> progress;
  const api::ControlFigureReport report =
      api::run_control_figure(flags.request, [&](std::size_t, std::size_t done, std::size_t total) {
        if (!progress) progress.emplace(total, 0, flags.progress, "reproduce", "curves");
        progress->step();
        if (done == total) {
          progress->finish();
          progress.reset();
        }
      });
  std::filesystem::create_directories(flags.out);
  for (const api::FigurePanel& panel : report.panels) {
    const GnuplotFigure figure(flags.out, panel.stem, format);
    figure.draw(outputs.add(figure.data(), csv_document(panel)), script_body(figure, panel));
    if (!flags.json) print_summary(panel, figure);
  }
  outputs.finish();
  if (flags.json) write_stdout(json_text(api::to_json(report)) + "\n");
}

}  // namespace

void add_control_figure_commands(CLI::App& reproduce) {
  for (const api::ControlFigureInfo& figure : api::control_figures()) {
    auto flags = std::make_shared<FigureFlags>();
    flags->request.figure = figure.figure;
    CLI::App* command = reproduce.add_subcommand(
        figure.name,
        figure.caption +
            (figure.figure == api::ControlFigure::fig3
                 ? ". Closed-loop Monte Carlo with SI model (b), rho_c = 0.9 (as the authors "
                   "computed it) and with model (a) at the caption's sigma_Z^2, plus the "
                   "project's optimized coefficients; CSV, picture and gnuplot script"
                 : ". Closed-loop Monte Carlo: the curves as published (the authors' code: "
                   "their gain range, shortcuts, draws, horizon and runs, compared with the "
                   "published figure) and the schemes as stated (at the authors' and the "
                   "caption's gain range, SI models (b) and (a)); a CSV, a picture and a gnuplot "
                   "script per panel"));
    add_folder(*command, "out", flags->out,
               "folder for the figures: per panel a picture, its data (.csv) and the gnuplot "
               "script drawing it (.gp)");
    add_metadata_flag(*command, flags->metadata);
    add_figure_format(*command, flags->format, true);
    const bool uncertain = figure.figure != api::ControlFigure::fig3;
    add_integer(*command, "runs", flags->request.runs, 2, 1L << 24,
                uncertain ? "independent runs of every curve, in [2, 16777216] (default: the "
                            "authors' for the published curves, 1024 for the others)"
                          : "independent runs, in [2, 16777216]")
        ->default_str(uncertain ? "" : "1024");
    add_integer(*command, "horizon", flags->request.horizon, 1, 100000,
                uncertain ? "horizon T of every curve, in [1, 100000] (default: the authors' for "
                            "the published curves, 200 for the others)"
                          : "horizon T, in [1, 100000]")
        ->default_str(uncertain ? "" : "200");
    if (uncertain)
      add_choice<api::FigureMode>(
          *command, "as", flags->request.as,
          "published (the authors' code for the figure: their gain range, shared draws, shortcuts, "
          "horizon and runs; compared with the published figure at t = 100, 128), stated (the "
          "schemes as the paper states them, at the authors' and the caption's gain range, SI "
          "models (b) and (a)) or both")
          ->default_str("both");
    command->add_flag("--json", flags->json,
                      "print one JSON object {\"figure\", \"curves\": [...]} (each curve's "
                      "label, as, encoder, scaling, gain_range, channel_power, cost_db and "
                      "cost_stderr_db for t = 1..T) instead of the summary");
    add_progress_flags(*command, flags->progress);
    command->callback([flags] { run_figure(*flags); });
  }
}

}  // namespace modjscc::cli
