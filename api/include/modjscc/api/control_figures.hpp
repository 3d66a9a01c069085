#pragma once
/// \file
/// The `reproduce fig3|fig4|fig5` job: the paper's control figures by closed-loop Monte Carlo,
/// each for SI model (b) at rho_c = 0.9 (as the authors computed them) and model (a) at the
/// caption's sigma_Z^2, with the caption's tuple, the authors' shortcuts next to the schemes as
/// stated, and the project's optimized coefficients.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "modjscc/api/choices.hpp"
#include "modjscc/api/simulate_job.hpp"

namespace modjscc::api {

enum class ControlFigure { fig3, fig4, fig5 };

/// The figure's subcommand name ("fig3") and its caption.
struct ControlFigureInfo {
  ControlFigure figure;
  std::string name, caption;
};
/// The three figures, in order.
std::vector<ControlFigureInfo> control_figures();

struct ControlFigureRequest {
  ControlFigure figure = ControlFigure::fig3;
  /// Runs and horizon of every curve; when not given, the published curves take the authors'
  /// (Fig. 4: 1024 runs, T = 256; Fig. 5: 64, 1024) and the others 1024 and 200.
  std::optional<long> runs, horizon;
  FigureMode as = FigureMode::both;  ///< Figs. 4-5

  void validate() const;
};

/// One simulated curve.
struct FigureCurve {
  std::string column, title;
  std::string as;  ///< "published" or "stated"
  bool dashed;     ///< worst-case scaling or an authors' shortcut: drawn dashed
  SimulateReport report;
  /// The published figure's level (dB) at t = 100 and t = 128, read from the authors' EPS.
  std::vector<double> published_db;
};

/// The figure for one set of curves.
struct FigurePanel {
  std::string stem;   ///< file name stem: "fig4_published", "fig4_stated_caption_range", ...
  std::string title;  ///< what the panel shows, with its setting
  SiModel si;
  std::vector<FigureCurve> curves;
  /// What the curves show against each other and the published levels, then the curves not
  /// drawn (their loop diverged) and why.
  std::vector<std::string> findings;
  std::string verdict;  ///< one short line for the picture
};

struct ControlFigureReport {
  ControlFigureInfo info;
  std::vector<FigurePanel> panels;
};

/// Called after each curve: (panel, curves done in it, curves in it).
using FigureProgress = std::function<void(std::size_t, std::size_t, std::size_t)>;

/// Simulates every curve (seed 1 for all: common random numbers, so the curves differ by their
/// schemes only). A curve whose loop diverges is left out and named in the findings.
ControlFigureReport run_control_figure(const ControlFigureRequest& request,
                                       const FigureProgress& progress = {});

/// {"figure": "fig4", "curves": [...]}: each curve's label, as, panel, encoder (linear, modulo
/// or two-sided), scaling (worst, random or null), gain_range ([lo, hi] of L'_1's state
/// component, or null), channel_power, channel_power_stderr, over_power, runs, horizon,
/// cost_db and cost_stderr_db (t = 1..T), and published_db where the published figure has it.
Json to_json(const ControlFigureReport& report);

/// "A +- s (a dB)" for a curve's last point.
std::string level_text(const simulate::SimulationResult& result);
/// "E[A^2] = p +- s" for a curve, with " OVER THE POWER CONSTRAINT" when over_power().
std::string power_text(const simulate::SimulationResult& result);
/// True when the channel power exceeds 1 by more than two standard errors.
bool over_power(const simulate::SimulationResult& result);

}  // namespace modjscc::api
