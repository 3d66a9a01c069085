#include "modjscc/api/control_figures.hpp"

#include <cmath>
#include <cstdio>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/riccati.hpp"
#include "modjscc/core/setting.hpp"

namespace modjscc::api {
namespace {

using simulate::DecoderPrior;
using simulate::Scaling;
using simulate::Scheme;
using simulate::SensorCode;
using simulate::SimulationOptions;

struct Curve {
  std::string column, title;
  SimulationOptions options;
  bool dashed = false;
};

// A shortcut in the authors' code next to the scheme as the paper states it.
struct Shortcut {
  std::string shortcut_column, exact_column, what;
};

struct Figure {
  ControlFigureInfo info;
  ControlSetup setup;
  double sigma_z2;  // the caption's SI noise, for the SI model (a) panel
  // The curves for one SI model, given the coefficients the project optimizes for it.
  std::function<std::vector<Curve>(const ModuloEncoder& optimized)> curves;
  std::vector<Shortcut> shortcuts;
  bool notes_gain_range;      // the sensor's range of L_t shapes the figure (Figs. 4-5)
  bool has_published_levels;  // the published levels are J_inf of Schemes 1-2 (Fig. 3)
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

std::vector<Curve> fig3_curves(const ModuloEncoder& optimized) {
  SimulationOptions published = scheme(Scheme::modulo), exact = scheme(Scheme::modulo),
                    best = scheme(Scheme::modulo);
  published.encoder = exact.encoder = caption_encoder;
  published.mse_update = simulate::MseUpdate::linear_minus_1db;
  best.encoder = optimized;
  return {
      {"two_sided", "Scheme 1, two-sided SI (benchmark)", scheme(Scheme::two_sided)},
      {"linear", "Scheme 2, linear", scheme(Scheme::linear)},
      {"modulo_published", "Scheme 3 as published (linear MSE - 1 dB recursion)", published, true},
      {"modulo_caption", "Scheme 3, caption's tuple", exact},
      {"modulo_optimized", "Scheme 3, optimized coefficients", best}};
}

std::vector<Figure> figures() {
  const double snr6 = from_db(6), snr9 = from_db(9);
  Figure fig3{{ControlFigure::fig3, "fig3",
               "Fig. 3: Schemes 1-3; SNR = 6 dB, sigma_W^2 = 1, lambda = 2, q = 5, r = 1, "
               "caption's tuple (0.75, -1.18, 3.2)"},
              ControlSetup(2, 1, snr6, 5, 1),
              1.0 / 8,
              fig3_curves,
              {{"modulo_published", "modulo_caption",
                "the published modulo curve's Kalman recursion assumed the linear scheme's P_{t|t} "
                "lowered by 1 dB instead of computing the modulo code's SDR"}},
              false,
              true};
  Figure fig4{{ControlFigure::fig4, "fig4",
               "Fig. 4: Scheme 4; SNR = 6 dB, sigma_W^2 = 1, lambda = 2, q = 5, r = 1, L_t in "
               "[L_t/3, 3 L_t], caption's tuple (0.75, -1.18, 3.2)"},
              ControlSetup(2, 1, snr6, 5, 1),
              1.0 / 6,
              [](const ModuloEncoder& optimized) {
                return uncertainty_curves(
                    {"two_sided", "Scheme 1, two-sided SI (benchmark)", scheme(Scheme::two_sided)},
                    Scheme::uncertain, optimized);
              },
              decoder_shortcuts(),
              true,
              false};
  Figure fig5{{ControlFigure::fig5, "fig5",
               "Fig. 5: Scheme 5; SNR = 9 dB, sigma_W^2 = 1, lambda = 2, Q = 5 I, r = 1, R_t = "
               "10, L_t in [L_t/3, 3 L_t], R_t in [R_t/3, 3 R_t]; cost: the state part q (X_t - "
               "R_t)^2"},
              ControlSetup(2, 1, snr9, 5, 1),
              12.0,
              [](const ModuloEncoder& optimized) {
                SimulationOptions benchmark = scheme(Scheme::tracking);
                benchmark.code = SensorCode::two_sided;
                return uncertainty_curves(
                    {"two_sided", "two-sided SI, full knowledge (benchmark)", benchmark},
                    Scheme::tracking, optimized);
              },
              decoder_shortcuts(),
              true,
              false};
  return {fig3, fig4, fig5};
}

const Figure& figure_of(ControlFigure which) {
  static const std::vector<Figure> all = figures();
  for (const Figure& figure : all)
    if (figure.info.figure == which) return figure;
  return all.front();
}

std::string format(const char* pattern, double a, double b = 0, double c = 0) {
  char line[256];
  std::snprintf(line, sizeof line, pattern, a, b, c);
  return line;
}

// The curve named `column`, or null when it was not simulated (its loop diverged).
const FigureCurve* find(const std::vector<FigureCurve>& curves, const std::string& column) {
  for (const FigureCurve& curve : curves)
    if (curve.column == column) return &curve;
  return nullptr;
}

std::vector<std::string> shortcut_notes(const Figure& figure, const FigurePanel& panel,
                                        long horizon) {
  std::vector<std::string> lines;
  for (const Shortcut& s : figure.shortcuts) {
    const FigureCurve *shortcut_curve = find(panel.curves, s.shortcut_column),
                      *exact_curve = find(panel.curves, s.exact_column);
    if (!shortcut_curve || !exact_curve) continue;
    const auto& shortcut = shortcut_curve->report.result;
    const auto& exact = exact_curve->report.result;
    const double difference = to_db(shortcut.cost_mean.back()) - to_db(exact.cost_mean.back());
    lines.push_back("note: " + s.what + ". At t = " + std::to_string(horizon) + ": " +
                    s.shortcut_column + " " + level_text(shortcut) + " against the exact scheme " +
                    s.exact_column + " " + level_text(exact) + format(": %+.3f dB", difference));
  }
  return lines;
}

std::string gain_range_note(const Figure& figure, const FigurePanel& panel) {
  const double lambda = figure.setup.lambda();
  const double gain = steady_state_riccati(lambda, figure.setup.q(), figure.setup.r()).L;
  const double low = panel.curves.back().report.plan.options.gain_range.low * gain;
  return "note: the sensor's P_X recursion runs with the gain it assumes; at worst-case scaling, "
         "L_min = " +
         format("%.4g", low) +
         " leaves |lambda - L_min| = " + format("%.4g", std::abs(lambda - low)) +
         (std::abs(lambda - low) > 1
              ? " > 1, so P_X grows geometrically and the channel input power falls toward 0: "
                "both codes are left with the SI (see each curve's power)"
              : " < 1");
}

// The published levels are the steady-state costs J_inf of Schemes 1 and 2.
std::vector<std::string> level_notes(const Figure& figure, const FigurePanel& panel) {
  std::vector<std::string> lines;
  const double both = two_sided_steady_state(figure.setup, panel.si).cost;
  const double linear = linear_steady_state(figure.setup, panel.si).cost;
  for (auto [column, reference] : {std::pair{"two_sided", both}, std::pair{"linear", linear}}) {
    const FigureCurve* curve = find(panel.curves, column);
    if (!curve) continue;
    const auto& r = curve->report.result;
    lines.push_back(std::string("level: ") + column + " " + level_text(r) + " against J_inf " +
                    format("%.5g (%.3f dB): %.2f standard errors", reference, to_db(reference),
                           (r.cost_mean.back() - reference) / r.cost_stderr.back()) +
                    "; the finite-horizon prediction at T is " +
                    format("%.5g", r.predicted_cost.back()));
  }
  return lines;
}

FigurePanel run_panel(const Figure& figure, const ControlFigureRequest& request, bool sensor_noise,
                      const std::function<void(std::size_t, std::size_t)>& progress) {
  FigurePanel panel{
      figure.info.name + (sensor_noise ? "_sensor_noise" : ""),
      "",
      sensor_noise ? SiModel::sensor_noise(figure.sigma_z2) : SiModel::correlation(0.9),
      {},
      {}};
  panel.title = figure.info.caption + "; " + panel.si.describe();
  const std::vector<Curve> curves =
      figure.curves(optimal_encoder(figure.setup, panel.si, Representative::lattice));
  std::vector<std::string> lost;
  for (const Curve& curve : curves) {
    SimulationPlan plan{figure.setup, panel.si, curve.options};
    plan.options.runs = static_cast<int>(request.runs);
    plan.options.horizon = static_cast<int>(request.horizon);
    plan.options.seed = 1;  // common random numbers: the curves differ by their schemes only
    try {
      panel.curves.push_back({curve.column, curve.title, curve.dashed, run_simulation(plan)});
    } catch (const outside_supported_range& error) {  // that loop diverged; keep the others
      lost.push_back("not drawn: " + curve.column + ": " + error.what());
    }
    if (progress) progress(&curve - curves.data() + 1, curves.size());
  }
  panel.findings = shortcut_notes(figure, panel, request.horizon);
  if (figure.notes_gain_range && !panel.curves.empty())
    panel.findings.push_back(gain_range_note(figure, panel));
  if (figure.has_published_levels) {
    const auto levels = level_notes(figure, panel);
    panel.findings.insert(panel.findings.end(), levels.begin(), levels.end());
  }
  panel.findings.insert(panel.findings.end(), lost.begin(), lost.end());
  return panel;
}

}  // namespace

std::vector<ControlFigureInfo> control_figures() {
  std::vector<ControlFigureInfo> infos;
  for (ControlFigure which : {ControlFigure::fig3, ControlFigure::fig4, ControlFigure::fig5})
    infos.push_back(figure_of(which).info);
  return infos;
}

void ControlFigureRequest::validate() const {
  require_in_range("runs", runs, 2, 1L << 24);
  require_in_range("horizon", horizon, 1, 100000);
}

ControlFigureReport run_control_figure(const ControlFigureRequest& request,
                                       const FigureProgress& progress) {
  request.validate();
  const Figure& figure = figure_of(request.figure);
  ControlFigureReport report{figure.info, request.runs, request.horizon, {}};
  for (bool sensor_noise : {false, true}) {
    const std::size_t index = report.panels.size();
    report.panels.push_back(
        run_panel(figure, request, sensor_noise, [&](std::size_t done, std::size_t total) {
          if (progress) progress(index, done, total);
        }));
  }
  return report;
}

std::string level_text(const simulate::SimulationResult& r) {
  const double mean = r.cost_mean.back(), stderr_ = r.cost_stderr.back();
  return format("%.5g +- %.2g (%.3f dB)", mean, stderr_, to_db(mean));
}

std::string power_text(const simulate::SimulationResult& r) {
  return format("E[A^2] = %.4g", r.channel_power);
}

}  // namespace modjscc::api
