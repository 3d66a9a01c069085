#include "control_figures.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>

#include "gnuplot.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/riccati.hpp"
#include "modjscc/core/setting.hpp"
#include "output.hpp"
#include "progress.hpp"
#include "provenance.hpp"
#include "simulate_command.hpp"

namespace modjscc::cli {
namespace {

using simulate::DecoderPrior;
using simulate::Scaling;
using simulate::Scheme;
using simulate::SensorCode;
using simulate::SimulationOptions;

struct FigureFlags {
  std::string out = ".";
  int runs = 1024, horizon = 200;
  bool quiet = false;
};

struct Curve {
  std::string column, title;
  SimulationOptions options;
  bool dashed = false;  // the authors' shortcut, drawn dashed
};

// A shortcut in the authors' code next to the scheme as the paper states it.
struct Shortcut {
  std::string shortcut_column, exact_column, what;
};

struct Figure {
  std::string name, caption;
  ControlSetup setup;
  double sigma_z2;  // the caption's SI noise, for the SI model (a) variant
  // The curves for one SI model, given the coefficients the project optimizes for it.
  std::function<std::vector<Curve>(const ModuloEncoder& optimized)> curves;
  std::vector<Shortcut> shortcuts;
};

// The captions' tuple, in the authors' (centroid) encoder family.
const ModuloEncoder caption_encoder(0.75, -1.18, 3.2, Representative::centroid);

SimulationOptions scheme(Scheme which) {
  SimulationOptions options;
  options.scheme = which;
  return options;
}

SimulationOptions with_code(SimulationOptions options, SensorCode code, Scaling scaling,
                            const ModuloEncoder& encoder,
                            DecoderPrior prior = DecoderPrior::prediction) {
  options.code = code;
  options.scaling = scaling;
  options.decoder_prior = prior;
  if (code == SensorCode::modulo) options.encoder = encoder;
  return options;
}

// The curves Figs. 4 and 5 share after their benchmark: the modulo code and its linear
// counterpart under both scalings, the authors' decoder, and the project's coefficients.
std::vector<Curve> uncertainty_curves(Curve benchmark, Scheme which,
                                      const ModuloEncoder& optimized) {
  std::vector<Curve> curves{std::move(benchmark)};
  const SimulationOptions base = scheme(which);
  for (Scaling scaling : {Scaling::worst_case, Scaling::randomized}) {
    const std::string suffix = scaling == Scaling::worst_case ? "worst" : "random";
    const std::string scaling_name =
        scaling == Scaling::worst_case ? "worst-case scaling" : "randomized scaling";
    curves.push_back({"modulo_" + suffix, "modulo, caption's tuple, " + scaling_name,
                      with_code(base, SensorCode::modulo, scaling, caption_encoder)});
    curves.push_back({"linear_" + suffix, "linear, " + scaling_name,
                      with_code(base, SensorCode::linear, scaling, caption_encoder)});
    curves.push_back(
        {"modulo_" + suffix + "_authors",
         "modulo, authors' decoder (prior N(0, P_X)), " + scaling_name,
         with_code(base, SensorCode::modulo, scaling, caption_encoder, DecoderPrior::state_power),
         true});
    curves.push_back({"modulo_" + suffix + "_optimized", "modulo, optimized, " + scaling_name,
                      with_code(base, SensorCode::modulo, scaling, optimized)});
  }
  return curves;
}

std::vector<Shortcut> decoder_shortcuts() {
  std::vector<Shortcut> shortcuts;
  for (const char* suffix : {"worst", "random"})
    shortcuts.push_back({std::string("modulo_") + suffix + "_authors",
                         std::string("modulo_") + suffix,
                         "the authors' decoder ignored the controller's prediction (prior N(0, "
                         "P_X) instead of N(Xhat_{t|t-1}, P_{t|t-1}))"});
  return shortcuts;
}

std::vector<Figure> figures() {
  const double snr6 = from_db(6), snr9 = from_db(9);
  Figure fig3{"fig3",
              "Fig. 3: Schemes 1-3; SNR = 6 dB, sigma_W^2 = 1, lambda = 2, q = 5, r = 1, caption's "
              "tuple (0.75, -1.18, 3.2)",
              ControlSetup(2, 1, snr6, 5, 1),
              1.0 / 8,
              [](const ModuloEncoder& optimized) {
                SimulationOptions published = scheme(Scheme::modulo),
                                  exact = scheme(Scheme::modulo), best = scheme(Scheme::modulo);
                published.encoder = exact.encoder = caption_encoder;
                published.mse_update = simulate::MseUpdate::linear_minus_1db;
                best.encoder = optimized;
                return std::vector<Curve>{
                    {"two_sided", "Scheme 1, two-sided SI (benchmark)", scheme(Scheme::two_sided)},
                    {"linear", "Scheme 2, linear", scheme(Scheme::linear)},
                    {"modulo_published", "Scheme 3 as published (linear MSE - 1 dB recursion)",
                     published, true},
                    {"modulo_caption", "Scheme 3, caption's tuple", exact},
                    {"modulo_optimized", "Scheme 3, optimized coefficients", best}};
              },
              {{"modulo_published", "modulo_caption",
                "the published modulo curve's Kalman recursion assumed the linear scheme's P_{t|t} "
                "lowered by 1 dB instead of computing the modulo code's SDR"}}};
  Figure fig4{"fig4",
              "Fig. 4: Scheme 4; SNR = 6 dB, sigma_W^2 = 1, lambda = 2, q = 5, r = 1, L_t in "
              "[L_t/3, 3 L_t], caption's tuple (0.75, -1.18, 3.2)",
              ControlSetup(2, 1, snr6, 5, 1),
              1.0 / 6,
              [](const ModuloEncoder& optimized) {
                return uncertainty_curves(
                    {"two_sided", "Scheme 1, two-sided SI (benchmark)", scheme(Scheme::two_sided)},
                    Scheme::uncertain, optimized);
              },
              decoder_shortcuts()};
  Figure fig5{
      "fig5",
      "Fig. 5: Scheme 5; SNR = 9 dB, sigma_W^2 = 1, lambda = 2, Q = 5 I, r = 1, R_t = "
      "10, L_t in [L_t/3, 3 L_t], R_t in [R_t/3, 3 R_t]; cost: the state part q (X_t - R_t)^2",
      ControlSetup(2, 1, snr9, 5, 1),
      12.0,
      [](const ModuloEncoder& optimized) {
        SimulationOptions benchmark = scheme(Scheme::tracking);
        benchmark.code = SensorCode::two_sided;
        return uncertainty_curves(
            {"two_sided", "two-sided SI, full knowledge (benchmark)", benchmark}, Scheme::tracking,
            optimized);
      },
      decoder_shortcuts()};
  return {fig3, fig4, fig5};
}

struct CurveResult {
  const Curve* curve;
  simulate::SimulationResult result;
};

// The curve named `column`, or null when it was not simulated (its loop diverged).
const CurveResult* find(const std::vector<CurveResult>& results, const std::string& column) {
  for (const CurveResult& r : results)
    if (r.curve->column == column) return &r;
  return nullptr;
}

std::string format(const char* pattern, double a, double b, double c) {
  char line[256];
  std::snprintf(line, sizeof line, pattern, a, b, c);
  return line;
}

// "A +- s (a dB)" for a curve's last point.
std::string level(const simulate::SimulationResult& r) {
  const double mean = r.cost_mean.back(), stderr_ = r.cost_stderr.back();
  return format("%.5g +- %.2g (%.3f dB)", mean, stderr_, to_db(mean));
}

std::string power(const simulate::SimulationResult& r) {
  return format("E[A^2] = %.4g", r.channel_power, 0, 0);
}

std::vector<std::string> notes(const Figure& figure, const std::vector<CurveResult>& results,
                               const SiModel& si, int horizon) {
  std::vector<std::string> lines;
  for (const Shortcut& s : figure.shortcuts) {
    const CurveResult *shortcut_curve = find(results, s.shortcut_column),
                      *exact_curve = find(results, s.exact_column);
    if (!shortcut_curve || !exact_curve) continue;
    const auto& shortcut = shortcut_curve->result;
    const auto& exact = exact_curve->result;
    const double difference = to_db(shortcut.cost_mean.back()) - to_db(exact.cost_mean.back());
    lines.push_back("note: " + s.what + ". At t = " + std::to_string(horizon) + ": " +
                    s.shortcut_column + " " + level(shortcut) + " against the exact scheme " +
                    s.exact_column + " " + level(exact) + format(": %+.3f dB", difference, 0, 0));
  }
  if (figure.name != "fig3") {
    const double lambda = figure.setup.lambda();
    const double gain = steady_state_riccati(lambda, figure.setup.q(), figure.setup.r()).L;
    const double low = results.back().curve->options.gain_range.low * gain;
    lines.push_back(
        "note: the sensor's P_X recursion runs with the gain it assumes; at worst-case scaling, "
        "L_min = " +
        format("%.4g", low, 0, 0) +
        " leaves |lambda - L_min| = " + format("%.4g", std::abs(lambda - low), 0, 0) +
        (std::abs(lambda - low) > 1
             ? " > 1, so P_X grows geometrically and the channel input power falls toward 0: "
               "both codes are left with the SI (see each curve's power)"
             : " < 1"));
  }
  if (figure.name == "fig3") {
    // The published levels are the steady-state costs J_inf of Schemes 1 and 2.
    const double both = two_sided_steady_state(figure.setup, si).cost;
    const double linear = linear_steady_state(figure.setup, si).cost;
    for (auto [column, reference] : {std::pair{"two_sided", both}, std::pair{"linear", linear}}) {
      const CurveResult* curve = find(results, column);
      if (!curve) continue;
      const auto& r = curve->result;
      lines.push_back(std::string("level: ") + column + " " + level(r) + " against J_inf " +
                      format("%.5g (%.3f dB): %.2f standard errors", reference, to_db(reference),
                             (r.cost_mean.back() - reference) / r.cost_stderr.back()) +
                      "; the finite-horizon prediction at T is " +
                      format("%.5g", r.predicted_cost.back(), 0, 0));
    }
  }
  return lines;
}

// A gnuplot single-quoted string: quotes doubled.
std::string gnuplot_string(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

void draw(const std::string& path, const std::string& title,
          const std::vector<CurveResult>& results) {
  static const char* colors[] = {"#000000", "#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                 "#ff7f0e", "#8c564b", "#e377c2", "#17becf", "#7f7f7f"};
  std::ostringstream script;
  script.precision(10);
  std::string wrapped = title;  // one line per clause
  for (std::size_t at = wrapped.find("; "); at != std::string::npos; at = wrapped.find("; "))
    wrapped.replace(at, 2, "\\n");
  script << gnuplot_preamble("--out", path) << "set title \"" << wrapped << "\" noenhanced\n"
         << "set xlabel 't'\nset ylabel 'average cost Jbar_t (dB)' noenhanced\nset grid\n"
         << "set key below noenhanced\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    script << "$c" << i << " << EOD\n";
    const auto& mean = results[i].result.cost_mean;
    for (std::size_t t = 0; t < mean.size(); ++t) script << t + 1 << ' ' << to_db(mean[t]) << '\n';
    script << "EOD\n";
  }
  script << "plot ";
  for (std::size_t i = 0; i < results.size(); ++i)
    script << (i ? ", \\\n     " : "") << "$c" << i << " using 1:2 with lines lw 2 "
           << (results[i].curve->dashed ? "dt 2 " : "") << "lc rgb '" << colors[i % 10]
           << "' title " << gnuplot_string(results[i].curve->title);
  script << "\n";
  run_gnuplot(script.str(), path);
}

void run_figure(const Figure& figure, const FigureFlags& flags) {
  std::filesystem::create_directories(flags.out);
  for (bool sensor_noise : {false, true}) {
    const SiModel si =
        sensor_noise ? SiModel::sensor_noise(figure.sigma_z2) : SiModel::correlation(0.9);
    const std::string stem =
        (std::filesystem::path(flags.out) / (figure.name + (sensor_noise ? "_sensor_noise" : "")))
            .string();
    gnuplot_preamble("--out", stem + ".png");
    const ModuloEncoder optimized = optimal_encoder(figure.setup, si, Representative::lattice);
    const std::vector<Curve> curves = figure.curves(optimized);
    std::vector<CurveResult> results;
    std::vector<std::string> lost;
    Progress progress(curves.size(), 0, flags.quiet);
    for (const Curve& curve : curves) {
      SimulationOptions options = curve.options;
      options.runs = flags.runs;
      options.horizon = flags.horizon;
      options.seed = 1;  // common random numbers: the curves differ by their schemes only
      try {
        results.push_back({&curve, simulate::simulate_closed_loop(figure.setup, si, options)});
      } catch (const outside_supported_range& error) {  // that loop diverged; keep the others
        lost.push_back("not drawn: " + curve.column + ": " + error.what());
      }
      progress.step();
    }
    progress.finish();

    const std::string title = figure.caption + "; " + si.describe();
    std::string csv = "# " + provenance_line() + "\n# " + title + "\n# runs " +
                      std::to_string(flags.runs) + ", horizon " + std::to_string(flags.horizon) +
                      ", seed 1 for every curve (common random numbers)\n";
    for (const CurveResult& r : results)
      csv += "# " + r.curve->column + ": " + r.curve->title + " | " +
             describe_simulation(figure.setup, si, r.curve->options) + " | " + power(r.result) +
             "\n";
    std::vector<std::string> findings = notes(figure, results, si, flags.horizon);
    findings.insert(findings.end(), lost.begin(), lost.end());
    for (const std::string& line : findings) csv += "# " + line + "\n";
    csv += "t";
    for (const CurveResult& r : results) {
      csv += "," + r.curve->column + "_mean," + r.curve->column + "_stderr";
      if (!r.result.predicted_cost.empty()) csv += "," + r.curve->column + "_predicted";
    }
    csv += "\n";
    for (int t = 0; t < flags.horizon; ++t) {
      csv += std::to_string(t + 1);
      for (const CurveResult& r : results) {
        csv += "," + number17(r.result.cost_mean[t]) + "," + number17(r.result.cost_stderr[t]);
        if (!r.result.predicted_cost.empty()) csv += "," + number17(r.result.predicted_cost[t]);
      }
      csv += "\n";
    }
    write_file_atomically(stem + ".csv", csv);
    draw(stem + ".png", title, results);

    std::cout << figure.name << " (" << si.describe() << "), Jbar_T at T = " << flags.horizon
              << ", " << flags.runs << " runs:\n";
    for (const CurveResult& r : results)
      std::cout << "  " << r.curve->column
                << std::string(26 - std::min<std::size_t>(25, r.curve->column.size()), ' ')
                << level(r.result) << ", " << power(r.result) << "\n";
    for (const std::string& line : findings) std::cout << "  " << line << "\n";
    std::cout << "  wrote " << stem << ".csv and " << stem << ".png\n";
  }
}

}  // namespace

void add_control_figure_commands(CLI::App& reproduce) {
  for (const Figure& figure : figures()) {
    auto flags = std::make_shared<FigureFlags>();
    CLI::App* command = reproduce.add_subcommand(
        figure.name, figure.caption +
                         ". Closed-loop Monte Carlo with SI model (b), rho_c = 0.9 (as the "
                         "authors computed it) and with model (a) at the caption's sigma_Z^2, "
                         "plus the project's optimized coefficients; CSV and PNG");
    command->add_option("--out", flags->out, "folder for the CSV and PNG files")
        ->capture_default_str();
    command->add_option("--runs", flags->runs, "independent runs, in [2, 16777216]")
        ->capture_default_str();
    command->add_option("--horizon", flags->horizon, "horizon T, in [1, 100000]")
        ->capture_default_str();
    command->add_flag("--quiet", flags->quiet, "no progress bar on stderr");
    command->callback([figure, flags] { run_figure(figure, *flags); });
  }
}

}  // namespace modjscc::cli
