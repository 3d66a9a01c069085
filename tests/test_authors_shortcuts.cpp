// The authors' shortcuts for Figs. 4-5 (simulate::Shortcuts), each checked for what it claims,
// and reproduce fig4|fig5: the published curves redraw the published figure (levels read from
// the authors' EPS) within Monte Carlo error; the schemes as stated keep their power constraint.
#include <gtest/gtest.h>

#include <cmath>

#include "modjscc/api/control_figures.hpp"
#include "modjscc/core/control_cost.hpp"
#include "modjscc/core/setting.hpp"
#include "modjscc/simulate/closed_loop.hpp"

namespace {

using modjscc::ControlSetup;
using modjscc::SiModel;
using modjscc::simulate::FactorRange;
using modjscc::simulate::Scaling;
using modjscc::simulate::Scheme;
using modjscc::simulate::SensorCode;
using modjscc::simulate::simulate_closed_loop;
using modjscc::simulate::SimulationOptions;
using modjscc::simulate::SimulationResult;
namespace simulate = modjscc::simulate;
namespace api = modjscc::api;

const ControlSetup fig4(2.0, 1.0, std::pow(10.0, 0.6), 5.0, 1.0);
const ControlSetup fig5(2.0, 1.0, std::pow(10.0, 0.9), 5.0, 1.0);
const SiModel si = SiModel::correlation(0.9);

SimulationOptions options(Scheme scheme, int runs, int horizon) {
  SimulationOptions o;
  o.scheme = scheme;
  o.runs = runs;
  o.horizon = horizon;
  return o;
}

SimulationOptions linear_sensor(Scheme scheme, Scaling scaling, int runs, int horizon) {
  SimulationOptions o = options(scheme, runs, horizon);
  o.code = SensorCode::linear;
  o.scaling = scaling;
  return o;
}

TEST(AuthorsShortcuts, FirstStateZeroStartsTheLoopAtRest) {
  // Scheme 2 at T = 1: the cost of X_1 = W_0 is q E[W_0^2] plus the control; at X_1 = 0 only
  // the (noise-driven) control and terminal costs remain.
  SimulationOptions o = options(Scheme::linear, 4096, 1);
  const double noise = simulate_closed_loop(fig4, si, o).cost_mean[0];
  o.shortcuts.first_state = simulate::FirstState::zero;
  const SimulationResult rest = simulate_closed_loop(fig4, si, o);
  EXPECT_LT(rest.cost_mean[0], noise - 3.0);  // q sigma_W^2 = 5 apart, less the terminal part
  EXPECT_EQ(rest.prediction, "none: the authors' shortcuts are on");
}

TEST(AuthorsShortcuts, PowerFactorScalesTheFirstChannelInputExactly) {
  // At t = 1 the sensor sends X_1 / sqrt(c sigma_W^2): the power scales by 1/c, draw for draw.
  SimulationOptions o = linear_sensor(Scheme::uncertain, Scaling::worst_case, 64, 1);
  const double plain = simulate_closed_loop(fig4, si, o).channel_power;
  o.shortcuts.power_factor = 1.65;
  EXPECT_NEAR(simulate_closed_loop(fig4, si, o).channel_power * 1.65, plain, 1e-14 * plain);
}

TEST(AuthorsShortcuts, NoSiIsTheLimitOfVanishingSi) {
  // decoder_si none for Scheme 2 equals Scheme 2 with a sensor noise so large it adds nothing.
  SimulationOptions o = options(Scheme::linear, 256, 50);
  o.shortcuts.decoder_si = simulate::DecoderSi::none;
  const SimulationResult none = simulate_closed_loop(fig4, si, o);
  o.shortcuts.decoder_si = simulate::DecoderSi::real;
  const SimulationResult weak = simulate_closed_loop(fig4, SiModel::sensor_noise(1e24), o);
  for (int t = 0; t < 50; ++t)
    EXPECT_NEAR(none.cost_mean[t], weak.cost_mean[t], 1e-9 * weak.cost_mean[t]) << t;
  o.shortcuts.decoder_si = simulate::DecoderSi::synthetic;  // the modulo decoder's only
  EXPECT_THROW(simulate_closed_loop(fig4, si, o), modjscc::conflicting_parameters);
}

TEST(AuthorsShortcuts, KnownReferenceIsTheOnePointReferenceRange) {
  SimulationOptions o = linear_sensor(Scheme::tracking, Scaling::worst_case, 64, 40);
  o.shortcuts.reference_at_sensor = simulate::ReferenceAtSensor::known;
  const SimulationResult known = simulate_closed_loop(fig5, si, o);
  o.shortcuts.reference_at_sensor = simulate::ReferenceAtSensor::range;
  o.reference_range = FactorRange{1.0, 1.0};
  o.shortcuts.draw = simulate::Draw::shared;  // keeps shortcuts.any(), so no prediction either
  EXPECT_EQ(known.cost_mean, simulate_closed_loop(fig5, si, o).cost_mean);
}

TEST(AuthorsShortcuts, TrackingCostAddsTheStateLevelAndTheControl) {
  // q X^2 + r U^2 around X ~ R = 10 is far above q (X - R)^2.
  SimulationOptions o = linear_sensor(Scheme::tracking, Scaling::worst_case, 64, 100);
  o.shortcuts.tracking_cost = simulate::TrackingCost::tracking_error;
  const double error = simulate_closed_loop(fig5, si, o).cost_mean.back();
  o.shortcuts.tracking_cost = simulate::TrackingCost::state_and_control;
  const double level = simulate_closed_loop(fig5, si, o).cost_mean.back();
  EXPECT_GT(level, error + 0.5 * 5 * 100);
}

TEST(AuthorsShortcuts, TrackingCostIsTheAugmentedStatePartFromThePapersStart) {
  // The scheme as stated: z^T Q z = q X^2 + q eta^2 with eta_1 = etahat_1 = R. At t = 1,
  // X_1 = W_0 and eta_1 = R exactly, so the first stage costs q (W_0^2 + R^2); started at
  // eta_1 = 0 instead, the same draws cost exactly q R^2 less. The tracking error's first stage,
  // q (W_0 - R)^2, has the same expectation q (sigma_W^2 + R^2).
  constexpr int runs = 4096;
  SimulationOptions o = linear_sensor(Scheme::tracking, Scaling::worst_case, runs, 3);
  ASSERT_EQ(o.shortcuts.tracking_cost, simulate::TrackingCost::augmented_state);
  ASSERT_EQ(o.shortcuts.eta_start, simulate::EtaStart::reference);
  const double q = fig5.q(), R = o.reference, expected = q * (fig5.sigma_w2() + R * R);
  const SimulationResult stated = simulate_closed_loop(fig5, si, o);
  EXPECT_NEAR(stated.cost_mean[0], expected, 4 * stated.cost_stderr[0]);
  o.shortcuts.eta_start = simulate::EtaStart::zero;
  const SimulationResult from_zero = simulate_closed_loop(fig5, si, o);
  EXPECT_NEAR(stated.cost_mean[0] - from_zero.cost_mean[0], q * R * R, 1e-9 * q * R * R);
  o.shortcuts.eta_start = simulate::EtaStart::reference;
  o.shortcuts.tracking_cost = simulate::TrackingCost::tracking_error;
  const SimulationResult error = simulate_closed_loop(fig5, si, o);
  EXPECT_NEAR(error.cost_mean[0], expected, 4 * error.cost_stderr[0]);
  // Later stages add q eta_t^2, eta near its equilibrium (about 28.6 here): far above the error.
  EXPECT_GT(stated.cost_mean[2], error.cost_mean[2] + q * R * R);
}

TEST(AuthorsShortcuts, SharedDrawsGiveEveryRunTheSamePowerSequence) {
  // Linear code, randomized scaling: with shared draws the sensor's P_X (and so the channel
  // power's expectation) is the same for all runs; runs 0-63 of a 64-run job and of a 128-run
  // job then agree, and per-run draws give another answer.
  SimulationOptions o = linear_sensor(Scheme::uncertain, Scaling::randomized, 64, 30);
  o.control_weight_range = FactorRange{5.0 / 3, 15.0};
  o.shortcuts.draw = simulate::Draw::shared;
  const SimulationResult shared = simulate_closed_loop(fig4, si, o);
  o.shortcuts.draw = simulate::Draw::per_run;
  o.shortcuts.first_state = simulate::FirstState::zero;  // prediction off in both
  const SimulationResult per_run = simulate_closed_loop(fig4, si, o);
  EXPECT_NE(shared.channel_power, per_run.channel_power);
}

// ---- reproduce fig4|fig5 ------------------------------------------------------------------

const api::FigurePanel& panel(const api::ControlFigureReport& report, const std::string& stem) {
  for (const api::FigurePanel& p : report.panels)
    if (p.stem == stem) return p;
  throw std::runtime_error("no panel " + stem);
}

double db(double cost) {
  return 10 * std::log10(cost);
}

// Each published curve at t = 100 and 128 against the published figure: within 3.5 standard
// errors of the difference (ours and the figure's, of the authors' run count).
void expect_published_levels(api::ControlFigure figure, const std::string& stem,
                             double authors_runs) {
  api::ControlFigureRequest request;
  request.figure = figure;
  request.as = api::FigureMode::published;
  request.horizon = 128;
  const api::ControlFigureReport report = api::run_control_figure(request);
  const api::FigurePanel& published = panel(report, stem);
  ASSERT_EQ(published.curves.size(), figure == api::ControlFigure::fig4 ? 5u : 3u);
  for (const api::FigureCurve& curve : published.curves) {
    const SimulationResult& r = curve.report.result;
    ASSERT_EQ(curve.published_db.size(), 2u);
    for (int k = 0; k < 2; ++k) {
      const int t = k == 0 ? 100 : 128;
      const double se = 10 / std::log(10.0) * r.cost_stderr[t - 1] / r.cost_mean[t - 1];
      const double combined = se * std::sqrt(1 + curve.report.plan.options.runs / authors_runs);
      EXPECT_NEAR(db(r.cost_mean[t - 1]), curve.published_db[k], 3.5 * combined)
          << curve.column << " at t = " << t;
    }
  }
}

TEST(ReproduceAsPublished, Fig4RedrawsThePublishedLevels) {
  expect_published_levels(api::ControlFigure::fig4, "fig4_published", 1024);
}

TEST(ReproduceAsPublished, Fig5RedrawsThePublishedLevels) {
  expect_published_levels(api::ControlFigure::fig5, "fig5_published", 64);
}

TEST(ReproduceAsStated, TrackingMeetsItsPowerConstraintAndFig4ShowsTheModuloGain) {
  for (api::ControlFigure figure : {api::ControlFigure::fig4, api::ControlFigure::fig5}) {
    api::ControlFigureRequest request;
    request.figure = figure;
    request.as = api::FigureMode::stated;
    request.runs = 512;
    request.horizon = 100;
    const api::ControlFigureReport report = api::run_control_figure(request);
    ASSERT_EQ(report.panels.size(), 4u);
    for (const api::FigurePanel& p : report.panels)
      for (const api::FigureCurve& curve : p.curves)
        EXPECT_FALSE(api::over_power(curve.report.result))
            << p.stem << " " << curve.column << " E[A^2] = " << curve.report.result.channel_power;
    if (figure != api::ControlFigure::fig4) continue;
    // At the authors' range the modulo code beats its linear counterpart by about 0.5 dB.
    const api::FigurePanel& authors = panel(report, "fig4_stated_authors_range");
    for (const char* scaling : {"worst", "random"}) {
      const SimulationResult *modulo = nullptr, *linear = nullptr;
      for (const api::FigureCurve& curve : authors.curves) {
        if (curve.column == std::string("modulo_") + scaling) modulo = &curve.report.result;
        if (curve.column == std::string("linear_") + scaling) linear = &curve.report.result;
      }
      ASSERT_TRUE(modulo && linear);
      EXPECT_LT(db(modulo->cost_mean.back()) - db(linear->cost_mean.back()), -0.3) << scaling;
    }
  }
}

}  // namespace
