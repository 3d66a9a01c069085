#include "modjscc/api/control_figures.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

#include "modjscc/api/choices.hpp"
#include "modjscc/api/paper_encoders.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/riccati.hpp"
#include "modjscc/core/setting.hpp"
#include "modjscc/quadrature/power.hpp"

namespace modjscc::api {
namespace {

using simulate::DecoderPrior;
using simulate::FactorRange;
using simulate::Scaling;
using simulate::Scheme;
using simulate::SensorCode;
using simulate::SimulationOptions;

struct Curve {
  std::string column, title;
  SimulationOptions options;
  bool dashed = false;
  std::vector<double> published_db = {};
};

// A shortcut in the authors' code next to the scheme as the paper states it (Fig. 3).
struct Shortcut {
  std::string shortcut_column, exact_column, what;
};

// One panel to simulate: its curves, with the runs and horizon they take by default.
struct PanelPlan {
  std::string stem, title, as;
  SiModel si;
  std::vector<Curve> curves;
  long runs, horizon;
  long authors_runs = 0;  // the run count of the published figure (published panels)
};

std::string format(const char* pattern, double a, double b = 0, double c = 0) {
  char line[256];
  std::snprintf(line, sizeof line, pattern, a, b, c);
  return line;
}

// The captions' tuple, in the authors' (centroid) encoder family: E[A^2] = 1.0197 as given.
const ModuloEncoder caption_encoder = control_figures_encoder();
// The same, rescaled to E[A^2] = 1: the scheme as stated meets its power constraint.
const ModuloEncoder& stated_encoder() {
  static const ModuloEncoder encoder = quadrature::scaled_to_unit_power(caption_encoder);
  return encoder;
}

SimulationOptions scheme(Scheme which) {
  SimulationOptions options;
  options.scheme = which;
  return options;
}

// ---- Fig. 3 ------------------------------------------------------------------------------

std::vector<Curve> fig3_curves(const ModuloEncoder& optimized) {
  SimulationOptions published = scheme(Scheme::modulo), exact = scheme(Scheme::modulo),
                    best = scheme(Scheme::modulo);
  published.encoder = exact.encoder = caption_encoder;
  published.mse_update = simulate::MseUpdate::linear_minus_1db;
  best.encoder = optimized;
  return {{"two_sided", "Scheme 1, two-sided SI (benchmark)", scheme(Scheme::two_sided)},
          {"linear", "Scheme 2, linear", scheme(Scheme::linear)},
          {"modulo_published", "Scheme 3 as published (linear MSE - 0.5 dB recursion)", published,
           true},
          {"modulo_caption", "Scheme 3, caption's tuple", exact},
          {"modulo_optimized", "Scheme 3, optimized coefficients", best}};
}

const ControlSetup fig3_setup(2, 1, from_db(6), 5, 1);

// ---- Figs. 4-5: the schemes as stated ----------------------------------------------------

// The sensor's gain range: the caption's factors of L_t, or the authors' control weights.
struct GainRangeChoice {
  std::string stem, words;
  bool weights;
  FactorRange range;
};

SimulationOptions state_sender(Scheme which, SensorCode code, Scaling scaling,
                               const GainRangeChoice& range) {
  SimulationOptions o = scheme(which);
  o.code = code;
  o.scaling = scaling;
  if (range.weights)
    o.control_weight_range = range.range;
  else
    o.gain_range = range.range;
  if (code == SensorCode::modulo) o.encoder = stated_encoder();
  return o;
}

const char* scaling_word(Scaling s) {
  return s == Scaling::worst_case ? "worst" : "random";
}
const char* scaling_words(Scaling s) {
  return s == Scaling::worst_case ? "worst-case scaling" : "randomized scaling";
}

std::vector<Curve> stated_curves(Curve benchmark, Scheme which, const GainRangeChoice& range) {
  std::vector<Curve> curves{std::move(benchmark)};
  for (Scaling scaling : {Scaling::worst_case, Scaling::randomized})
    for (SensorCode code : {SensorCode::linear, SensorCode::modulo})
      curves.push_back(
          {std::string(code == SensorCode::linear ? "linear_" : "modulo_") + scaling_word(scaling),
           std::string(code == SensorCode::linear ? "linear" : "modulo") + ", " +
               scaling_words(scaling),
           state_sender(which, code, scaling, range), scaling == Scaling::worst_case});
  return curves;
}

// ---- Figs. 4-5: as published (docs/paper-differences.md)
// ---------------------------------------------------

// The levels (dB) of the published figures at t = 100 and t = 128, read from the vector
// paths of the authors' EPS files (ControlUncertain_Q5R1_SI09_Combined.eps and
// referenceTracking_Uncertainity_Q5R1_randomized.eps); about 0.01 dB of reading error.
const std::vector<double> fig4_linear_worst{11.744, 11.743}, fig4_linear_random{11.552, 11.569},
    fig4_modulo_worst{11.264, 11.254}, fig4_modulo_random{11.141, 11.143},
    fig4_two_sided{9.957, 9.975};
const std::vector<double> fig5_linear{31.427, 31.446}, fig5_modulo{30.037, 29.997},
    fig5_two_sided{27.833, 27.857};

const double authors_linear_mse_factor = std::pow(10.0, -2.85 / 20);

std::vector<Curve> fig4_published() {
  const GainRangeChoice range{"", "", true, {5.0 / 3, 15.0}};  // r' in [q/3, 3q]
  SimulationOptions benchmark = scheme(Scheme::two_sided);
  benchmark.shortcuts.first_state = simulate::FirstState::zero;
  std::vector<Curve> curves{
      {"two_sided", "two-sided SI (as published)", benchmark, false, fig4_two_sided}};
  for (Scaling scaling : {Scaling::worst_case, Scaling::randomized}) {
    const bool worst = scaling == Scaling::worst_case;
    for (SensorCode code : {SensorCode::linear, SensorCode::modulo}) {
      SimulationOptions o = state_sender(Scheme::uncertain, code, scaling, range);
      simulate::Shortcuts& s = o.shortcuts;
      s.first_state = simulate::FirstState::zero;
      s.si_noise = simulate::SiNoise::state_power;
      s.draw = simulate::Draw::shared;
      const bool linear = code == SensorCode::linear;
      if (linear) {
        s.linear_mse_factor = authors_linear_mse_factor;
      } else {
        o.encoder = caption_encoder;
        o.decoder_prior = DecoderPrior::state_power;
        s.modulo_mse = simulate::ModuloMse::constant;
      }
      curves.push_back({std::string(linear ? "linear_" : "modulo_") + scaling_word(scaling),
                        std::string(linear ? "linear" : "modulo") + ", " + scaling_words(scaling) +
                            " (as published)",
                        o, worst,
                        linear ? (worst ? fig4_linear_worst : fig4_linear_random)
                               : (worst ? fig4_modulo_worst : fig4_modulo_random)});
    }
  }
  return curves;
}

std::vector<Curve> fig5_published() {
  const GainRangeChoice range{"", "", true, {1.0 / 3, 3.0}};  // r' in [r/3, 3r]
  SimulationOptions benchmark = scheme(Scheme::tracking);
  benchmark.code = SensorCode::two_sided;
  benchmark.shortcuts.decoder_si = simulate::DecoderSi::none;
  benchmark.shortcuts.tracking_cost = simulate::TrackingCost::state_and_control;
  benchmark.shortcuts.eta_start = simulate::EtaStart::reference;
  std::vector<Curve> curves{
      {"two_sided", "two-sided benchmark, no SI (as published)", benchmark, false, fig5_two_sided}};
  for (SensorCode code : {SensorCode::linear, SensorCode::modulo}) {
    SimulationOptions o = state_sender(Scheme::tracking, code, Scaling::randomized, range);
    simulate::Shortcuts& s = o.shortcuts;
    s.draw = simulate::Draw::shared;
    s.reference_at_sensor = simulate::ReferenceAtSensor::known;
    s.tracking_cost = simulate::TrackingCost::state_and_control;
    s.eta_start = simulate::EtaStart::reference;
    const bool linear = code == SensorCode::linear;
    if (linear) {
      s.power_factor = 0.925;
      s.decoder_si = simulate::DecoderSi::none;
    } else {
      o.encoder = caption_encoder;
      o.decoder_prior = DecoderPrior::state_power;
      s.power_factor = 1.65;
      s.decoder_si = simulate::DecoderSi::synthetic;
      s.modulo_mse = simulate::ModuloMse::linear_minus_1db;
    }
    curves.push_back(
        {std::string(linear ? "linear" : "modulo") + "_random",
         std::string(linear ? "linear" : "modulo") + ", randomized scaling (as published)", o,
         false, linear ? fig5_linear : fig5_modulo});
  }
  return curves;
}

// ---- The figures -------------------------------------------------------------------------

struct UncertaintyFigure {
  ControlSetup setup;
  Scheme which;
  double sigma_z2;      // the caption's SI noise, for the SI model (a) panels
  std::string setting;  // the caption's setting in words, for titles
  Curve benchmark;
  std::vector<Curve> (*published)();
  long published_runs, published_horizon;
  GainRangeChoice authors_range, caption_range;
};

const UncertaintyFigure& uncertainty_figure(ControlFigure which) {
  static const UncertaintyFigure fig4{
      ControlSetup(2, 1, from_db(6), 5, 1),
      Scheme::uncertain,
      1.0 / 6,
      "SNR 6 dB, λ = 2, σ_W² = 1, q = 5, r = 1",
      {"two_sided", "two-sided SI (benchmark)", scheme(Scheme::two_sided)},
      fig4_published,
      1024,
      256,
      {"authors_range", "the authors' range: L' from r' ∈ [q/3, 3q]", true, {5.0 / 3, 15.0}},
      {"caption_range", "the caption's range L' ∈ [L/3, 3L]", false, {1.0 / 3, 3.0}}};
  static const UncertaintyFigure fig5 = [] {
    SimulationOptions benchmark = scheme(Scheme::tracking);
    benchmark.code = SensorCode::two_sided;
    return UncertaintyFigure{ControlSetup(2, 1, from_db(9), 5, 1),
                             Scheme::tracking,
                             12.0,
                             "SNR 9 dB, λ = 2, σ_W² = 1, Q = 5 I, r = 1, R = 10",
                             {"two_sided", "two-sided SI, full knowledge (benchmark)", benchmark},
                             fig5_published,
                             64,
                             1024,
                             {"authors_range",
                              "the authors' range: L' from r' ∈ [r/3, 3r], R' ∈ [R/3, 3R]",
                              true,
                              {1.0 / 3, 3.0}},
                             {"caption_range",
                              "the caption's range L' ∈ [L/3, 3L], R' ∈ [R/3, 3R]",
                              false,
                              {1.0 / 3, 3.0}}};
  }();
  return which == ControlFigure::fig4 ? fig4 : fig5;
}

std::string caption_of(ControlFigure which) {
  switch (which) {
    case ControlFigure::fig3:
      return "Fig. 3: Schemes 1-3; SNR = 6 dB, sigma_W^2 = 1, lambda = 2, q = 5, r = 1, "
             "caption's tuple (0.75, -1.18, 3.2)";
    case ControlFigure::fig4:
      return "Fig. 4: Scheme 4 (cost uncertainty); SNR = 6 dB, sigma_W^2 = 1, lambda = 2, q = 5, "
             "r = 1, caption's tuple (0.75, -1.18, 3.2)";
    case ControlFigure::fig5:
      return "Fig. 5: Scheme 5 (reference tracking); SNR = 9 dB, sigma_W^2 = 1, lambda = 2, Q = 5 "
             "I, r = 1, R_t = 10, caption's tuple (0.75, -1.18, 3.2)";
  }
  return "";
}

std::string si_words(const SiModel& si) {
  return si.is_correlation_model() ? format("ρ_c = %.3g", si.parameter())
                                   : format("σ_Z² = %.4g", si.parameter());
}

std::vector<PanelPlan> panel_plans(const ControlFigureRequest& request) {
  const long runs = request.runs.value_or(1024), horizon = request.horizon.value_or(200);
  const std::string name = request.figure == ControlFigure::fig3   ? "fig3"
                           : request.figure == ControlFigure::fig4 ? "fig4"
                                                                   : "fig5";
  std::vector<PanelPlan> plans;
  if (request.figure == ControlFigure::fig3) {
    for (bool sensor_noise : {false, true}) {
      const SiModel si = sensor_noise ? SiModel::sensor_noise(1.0 / 8) : SiModel::correlation(0.9);
      plans.push_back(
          {name + (sensor_noise ? "_sensor_noise" : ""),
           "Fig. 3, Schemes 1-3: SNR 6 dB, λ = 2, σ_W² = 1, q = 5, r = 1, " + si_words(si),
           "stated", si, fig3_curves(optimal_encoder(fig3_setup, si, Representative::lattice)),
           runs, horizon});
    }
    return plans;
  }
  const UncertaintyFigure& figure = uncertainty_figure(request.figure);
  const std::string label = request.figure == ControlFigure::fig4 ? "Fig. 4" : "Fig. 5";
  if (request.as != FigureMode::stated)
    plans.push_back({name + "_published",
                     label + " as published (the authors' code): " + figure.setting +
                         ", ρ_c = 0.9, " + figure.authors_range.words,
                     "published", SiModel::correlation(0.9), figure.published(),
                     request.runs.value_or(figure.published_runs),
                     request.horizon.value_or(figure.published_horizon), figure.published_runs});
  if (request.as != FigureMode::published)
    for (const GainRangeChoice* range : {&figure.authors_range, &figure.caption_range})
      for (bool sensor_noise : {false, true}) {
        const SiModel si =
            sensor_noise ? SiModel::sensor_noise(figure.sigma_z2) : SiModel::correlation(0.9);
        plans.push_back({name + "_stated_" + range->stem + (sensor_noise ? "_sensor_noise" : ""),
                         label + " as stated: " + figure.setting + ", " + si_words(si) + ", " +
                             range->words + ", caption's tuple at E[A²] = 1",
                         "stated", si, stated_curves(figure.benchmark, figure.which, *range), runs,
                         horizon});
      }
  return plans;
}

// ---- Findings ----------------------------------------------------------------------------

// The curve named `column`, or null when it was not simulated (its loop diverged).
const FigureCurve* find(const std::vector<FigureCurve>& curves, const std::string& column) {
  for (const FigureCurve& curve : curves)
    if (curve.column == column) return &curve;
  return nullptr;
}

double db_stderr(const simulate::SimulationResult& r, std::size_t t) {
  return 10 / std::log(10.0) * r.cost_stderr[t] / r.cost_mean[t];
}

// Fig. 3's shortcut against the scheme as stated, at t = T.
std::vector<std::string> fig3_notes(const FigurePanel& panel) {
  std::vector<std::string> lines;
  const FigureCurve *shortcut_curve = find(panel.curves, "modulo_published"),
                    *exact_curve = find(panel.curves, "modulo_caption");
  if (shortcut_curve && exact_curve) {
    const auto& shortcut = shortcut_curve->report.result;
    const auto& exact = exact_curve->report.result;
    lines.push_back(
        "note: the published modulo curve's Kalman recursion assumed the linear scheme's "
        "P_{t|t} times 10^(-1/20) (0.5 dB lower) instead of computing the modulo code's SDR. "
        "At t = " +
        std::to_string(shortcut.cost_mean.size()) + ": modulo_published " + level_text(shortcut) +
        " against the exact scheme modulo_caption " + level_text(exact) +
        format(": %+.3f dB", to_db(shortcut.cost_mean.back()) - to_db(exact.cost_mean.back())));
  }
  // The published levels are the steady-state costs J_inf of Schemes 1 and 2.
  const double both = two_sided_steady_state(fig3_setup, panel.si).cost;
  const double linear = linear_steady_state(fig3_setup, panel.si).cost;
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

// The published curves against the published figure at t = 100 and 128.
std::vector<std::string> published_notes(const FigurePanel& panel, long authors_runs,
                                         std::string& verdict) {
  std::vector<std::string> lines;
  double worst_z = 0;
  bool compared = false;
  for (const FigureCurve& curve : panel.curves) {
    const auto& r = curve.report.result;
    std::string line = "published: " + curve.column;
    const long ts[] = {100, 128};
    for (std::size_t k = 0; k < curve.published_db.size(); ++k) {
      const std::size_t t = static_cast<std::size_t>(ts[k]);
      if (r.cost_mean.size() < t) continue;
      // The published curve is a Monte Carlo estimate too, of the authors' run count: its
      // error is ours scaled by sqrt(our runs / theirs), and the two combine.
      const double db = to_db(r.cost_mean[t - 1]), se = db_stderr(r, t - 1);
      const double figure_se = se * std::sqrt(static_cast<double>(curve.report.plan.options.runs) /
                                              static_cast<double>(authors_runs));
      const double z = (db - curve.published_db[k]) / std::hypot(se, figure_se);
      worst_z = std::max(worst_z, std::abs(z));
      compared = true;
      line += format(" | t = %.0f: %.3f +- %.3f dB", static_cast<double>(t), db, se) +
              format(", figure %.3f dB: %+.3f dB, %+.1f combined SE", curve.published_db[k],
                     db - curve.published_db[k], z);
    }
    lines.push_back(line + " | " + power_text(r));
  }
  verdict = compared ? format(
                           "as published: the authors' code redrawn; levels at t = 100 and 128 "
                           "within %.1f combined standard errors of the published figure",
                           worst_z)
                     : "as published: the authors' code redrawn (T < 100: no published level)";
  return lines;
}

// The modulo code against its linear counterpart, per scaling, at t = T.
std::vector<std::string> gap_notes(const FigurePanel& panel, std::string& verdict) {
  std::vector<std::string> lines;
  std::string gaps;
  for (const char* scaling : {"worst", "random"}) {
    const FigureCurve *modulo = find(panel.curves, std::string("modulo_") + scaling),
                      *linear = find(panel.curves, std::string("linear_") + scaling);
    if (!modulo || !linear) continue;
    const auto &m = modulo->report.result, &l = linear->report.result;
    const std::size_t t = m.cost_mean.size() - 1;
    const double gap = to_db(m.cost_mean[t]) - to_db(l.cost_mean[t]);
    const double se = std::hypot(db_stderr(m, t), db_stderr(l, t));
    lines.push_back(
        std::string("gap: modulo - linear, ") + scaling +
        format(" scaling, at t = %.0f: %+.3f +- %.3f dB", static_cast<double>(t + 1), gap, se) +
        " (standard errors combined as if independent: the curves share their "
        "random numbers, so this overstates the error)");
    gaps += std::string(gaps.empty() ? "" : ", ") + scaling + format(" %+.2f dB", gap);
  }
  verdict = "as stated: modulo - linear at t = T: " + (gaps.empty() ? "n/a" : gaps);
  return lines;
}

// The sensor's P_X recursion compounds by z -> (A - B L') z at its worst-case gain L': by
// |lambda - L'| for Scheme 4, by the spectral radius of A - B L' for Scheme 5's vector gains.
std::string gain_range_note(const FigurePanel& panel) {
  const SimulateReport* report = nullptr;
  for (const FigureCurve& curve : panel.curves)
    if (simulate::scheme_traits(curve.report.plan.options).uses_scaling) report = &curve.report;
  if (!report) return "";
  const simulate::SimulationOptions& options = report->plan.options;
  const Eigen::RowVector2d worst =
      simulate::sensor_gain_range(report->plan.setup, report->plan.si, options, 1).worst;
  const double lambda = report->plan.setup.lambda();
  std::string gain_text, factor_name;
  double factor = 0;
  if (options.scheme == Scheme::tracking) {
    const Eigen::Matrix2d F = integral_action_dynamics(lambda) - integral_action_input() * worst;
    factor = F.eigenvalues().cwiseAbs().maxCoeff();
    gain_text = format("L'_min = (%.4g, %.4g)", worst(0), worst(1));
    factor_name = "the spectral radius of A - B L'_min";
  } else {
    factor = std::abs(lambda - worst(0));
    gain_text = format("L_min = %.4g", worst(0));
    factor_name = "|lambda - L_min|";
  }
  return "note: the sensor's P_X recursion runs with the gain it assumes; at worst-case scaling, " +
         gain_text + " (at t = 1) leaves " + factor_name + " = " + format("%.4g", factor) +
         (factor > 1 ? " > 1, so P_X grows geometrically and the channel input power falls toward "
                       "0: both codes are left with the SI (see each curve's power)"
                     : " < 1: P_X stays bounded");
}

std::vector<std::string> power_notes(const FigurePanel& panel) {
  std::vector<std::string> lines;
  for (const FigureCurve& curve : panel.curves)
    if (over_power(curve.report.result))
      lines.push_back("power: " + curve.column + " exceeds the power constraint, " +
                      power_text(curve.report.result));
  return lines;
}

FigurePanel run_panel(const PanelPlan& plan, const ControlSetup& setup,
                      const std::function<void(std::size_t, std::size_t)>& progress) {
  FigurePanel panel{plan.stem, plan.title, plan.si, {}, {}, ""};
  std::vector<std::string> lost;
  for (const Curve& curve : plan.curves) {
    SimulationPlan simulation{setup, plan.si, curve.options};
    simulation.options.runs = static_cast<int>(plan.runs);
    simulation.options.horizon = static_cast<int>(plan.horizon);
    simulation.options.seed = 1;  // common random numbers: the curves differ by their schemes only
    try {
      panel.curves.push_back({curve.column, curve.title, plan.as, curve.dashed,
                              run_simulation(simulation), curve.published_db});
    } catch (const outside_supported_range& error) {  // that loop diverged; keep the others
      lost.push_back("not drawn: " + curve.column + ": " + error.what());
    }
    if (progress) progress(&curve - plan.curves.data() + 1, plan.curves.size());
  }
  if (plan.stem.rfind("fig3", 0) == 0)
    panel.findings = fig3_notes(panel);
  else if (plan.as == "published")
    panel.findings = published_notes(panel, plan.authors_runs, panel.verdict);
  else
    panel.findings = gap_notes(panel, panel.verdict);
  if (plan.stem.rfind("fig3", 0) != 0) {
    const std::string note = gain_range_note(panel);
    if (!note.empty()) panel.findings.push_back(note);
  }
  const auto powers = power_notes(panel);
  panel.findings.insert(panel.findings.end(), powers.begin(), powers.end());
  panel.findings.insert(panel.findings.end(), lost.begin(), lost.end());
  return panel;
}

}  // namespace

std::vector<ControlFigureInfo> control_figures() {
  std::vector<ControlFigureInfo> infos;
  for (auto [which, name] :
       {std::pair{ControlFigure::fig3, "fig3"}, std::pair{ControlFigure::fig4, "fig4"},
        std::pair{ControlFigure::fig5, "fig5"}})
    infos.push_back({which, name, caption_of(which)});
  return infos;
}

void ControlFigureRequest::validate() const {
  if (runs) require_in_range("runs", *runs, 2, 1L << 24);
  if (horizon) require_in_range("horizon", *horizon, 1, 100000);
}

ControlFigureReport run_control_figure(const ControlFigureRequest& request,
                                       const FigureProgress& progress) {
  request.validate();
  ControlFigureReport report{control_figures()[static_cast<std::size_t>(request.figure)], {}};
  const ControlSetup setup =
      request.figure == ControlFigure::fig3 ? fig3_setup : uncertainty_figure(request.figure).setup;
  for (const PanelPlan& plan : panel_plans(request)) {
    const std::size_t index = report.panels.size();
    report.panels.push_back(run_panel(plan, setup, [&](std::size_t done, std::size_t total) {
      if (progress) progress(index, done, total);
    }));
  }
  return report;
}

Json to_json(const ControlFigureReport& report) {
  Json curves = Json::array();
  for (const FigurePanel& panel : report.panels)
    for (const FigureCurve& curve : panel.curves) {
      const SimulationPlan& plan = curve.report.plan;
      const simulate::SimulationOptions& o = plan.options;
      const simulate::SimulationResult& r = curve.report.result;
      const simulate::SchemeTraits traits = simulate::scheme_traits(o);
      std::vector<double> cost_db, stderr_db;
      for (std::size_t t = 0; t < r.cost_mean.size(); ++t) {
        cost_db.push_back(to_db(r.cost_mean[t]));
        stderr_db.push_back(db_stderr(r, t));
      }
      Json item = {{"label", curve.title},
                   {"column", curve.column},
                   {"panel", panel.stem},
                   {"as", curve.as},
                   {"si_model", panel.si.describe()},
                   {"encoder", choice_name(traits.code)},
                   {"scaling", traits.uses_scaling ? Json(choice_name(o.scaling)) : Json(nullptr)},
                   {"gain_range", nullptr},
                   {"channel_power", r.channel_power},
                   {"channel_power_stderr", r.channel_power_stderr},
                   {"over_power", over_power(r)},
                   {"runs", o.runs},
                   {"horizon", o.horizon},
                   {"cost_db", cost_db},
                   {"cost_stderr_db", stderr_db}};
      if (traits.uses_scaling) {
        const simulate::GainRange range = simulate::sensor_gain_range(plan.setup, plan.si, o, 1);
        item["gain_range"] = {std::min(range.worst(0), range.other(0)),
                              std::max(range.worst(0), range.other(0))};
      }
      if (!curve.published_db.empty())
        item["published_db"] = {{"t", {100, 128}}, {"cost_db", curve.published_db}};
      curves.push_back(item);
    }
  return {{"figure", report.info.name}, {"curves", curves}};
}

std::string level_text(const simulate::SimulationResult& r) {
  const double mean = r.cost_mean.back(), stderr_ = r.cost_stderr.back();
  return format("%.5g +- %.2g (%.3f dB)", mean, stderr_, to_db(mean));
}

bool over_power(const simulate::SimulationResult& r) {
  return r.channel_power > 1 + 2 * r.channel_power_stderr;
}

std::string power_text(const simulate::SimulationResult& r) {
  return format("E[A^2] = %.4g +- %.2g", r.channel_power, r.channel_power_stderr) +
         (over_power(r) ? " OVER THE POWER CONSTRAINT" : "");
}

}  // namespace modjscc::api
