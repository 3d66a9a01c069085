#pragma once
/// \file
/// The `reproduce fig3|fig4|fig5` job: the paper's control figures by closed-loop Monte Carlo,
/// each for SI model (b) at rho_c = 0.9 (as the authors computed them) and model (a) at the
/// caption's sigma_Z^2, with the caption's tuple, the authors' shortcuts next to the schemes as
/// stated, and the project's optimized coefficients.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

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
  long runs = 1024;    ///< in [2, 2^24]
  long horizon = 200;  ///< in [1, 100000]

  void validate() const;
};

/// One simulated curve.
struct FigureCurve {
  std::string column, title;
  bool dashed;  ///< an authors' shortcut, drawn dashed
  SimulateReport report;
};

/// The figure for one SI model.
struct FigurePanel {
  std::string stem;   ///< file name stem: "fig4" or "fig4_sensor_noise"
  std::string title;  ///< caption and SI model
  SiModel si;
  std::vector<FigureCurve> curves;
  /// What the curves show against each other and the published levels, then the curves not
  /// drawn (their loop diverged) and why.
  std::vector<std::string> findings;
};

struct ControlFigureReport {
  ControlFigureInfo info;
  long runs, horizon;
  std::vector<FigurePanel> panels;
};

/// Called after each curve: (panel, curves done in it, curves in it).
using FigureProgress = std::function<void(std::size_t, std::size_t, std::size_t)>;

/// Simulates every curve (seed 1 for all: common random numbers, so the curves differ by their
/// schemes only). A curve whose loop diverges is left out and named in the findings.
ControlFigureReport run_control_figure(const ControlFigureRequest& request,
                                       const FigureProgress& progress = {});

/// "A +- s (a dB)" for a curve's last point.
std::string level_text(const simulate::SimulationResult& result);
/// "E[A^2] = p" for a curve.
std::string power_text(const simulate::SimulationResult& result);

}  // namespace modjscc::api
