// The P_X the sensor of Schemes 4-5 scales by (PxRecursion): the paper's recursion read
// literally (compound), the assumed gain for one step from the true past (current_step), and
// the true E[X_t^2] (oracle), each checked for what it claims.
#include <gtest/gtest.h>

#include <cmath>

#include "modjscc/core/control_cost.hpp"
#include "modjscc/core/encoder.hpp"
#include "modjscc/simulate/closed_loop.hpp"

namespace {

using modjscc::ControlSetup;
using modjscc::ModuloEncoder;
using modjscc::Representative;
using modjscc::SiModel;
using modjscc::simulate::FactorRange;
using modjscc::simulate::PxRecursion;
using modjscc::simulate::Scaling;
using modjscc::simulate::Scheme;
using modjscc::simulate::SensorCode;
using modjscc::simulate::simulate_closed_loop;
using modjscc::simulate::SimulationOptions;

const ControlSetup fig4(2.0, 1.0, std::pow(10.0, 0.6), 5.0, 1.0);
const ControlSetup fig5(2.0, 1.0, std::pow(10.0, 0.9), 5.0, 1.0);
const SiModel si = SiModel::correlation(0.9);

SimulationOptions sensor(Scheme scheme, SensorCode code, Scaling scaling, PxRecursion recursion,
                         int runs, int horizon) {
  SimulationOptions o;
  o.scheme = scheme;
  o.code = code;
  o.scaling = scaling;
  o.px_recursion = recursion;
  o.runs = runs;
  o.horizon = horizon;
  if (code == SensorCode::modulo)
    o.encoder = ModuloEncoder(0.7, -1.1, 3.2, Representative::centroid);
  return o;
}

TEST(SensorPowerRecursion, CurrentStepIsCompoundWhenTheGainIsKnown) {
  // With L' = L (and R' = R) the one-step recursion from the true past is the compound one.
  for (Scheme scheme : {Scheme::uncertain, Scheme::tracking})
    for (SensorCode code : {SensorCode::linear, SensorCode::modulo}) {
      SimulationOptions compound =
          sensor(scheme, code, Scaling::worst_case, PxRecursion::compound, 32, 25);
      compound.gain_range = {1.0, 1.0};
      compound.reference_range = {1.0, 1.0};
      SimulationOptions current = compound;
      current.px_recursion = PxRecursion::current_step;
      const ControlSetup& setup = scheme == Scheme::tracking ? fig5 : fig4;
      const auto a = simulate_closed_loop(setup, si, compound);
      const auto b = simulate_closed_loop(setup, si, current);
      EXPECT_EQ(a.cost_mean, b.cost_mean) << static_cast<int>(scheme) << static_cast<int>(code);
      EXPECT_EQ(a.channel_power, b.channel_power);
    }
}

TEST(SensorPowerRecursion, OracleScalesByTheTrueStatePower) {
  // The linear code sends A = X_t / sqrt(P_X): with P_X = E[X_t^2] its mean power is 1 within
  // Monte Carlo error, whatever the sensor's gain range; the compound recursion at the caption's
  // worst case [L/3, 3L] is far from it (P_X compounds by (lambda - L/3)^2 = 1.97 a step).
  for (Scaling scaling : {Scaling::worst_case, Scaling::randomized}) {
    const auto oracle = simulate_closed_loop(
        fig4, si,
        sensor(Scheme::uncertain, SensorCode::linear, scaling, PxRecursion::oracle, 4096, 40));
    EXPECT_NEAR(oracle.channel_power, 1.0, 0.03) << static_cast<int>(scaling);
  }
  const auto compound =
      simulate_closed_loop(fig4, si,
                           sensor(Scheme::uncertain, SensorCode::linear, Scaling::worst_case,
                                  PxRecursion::compound, 256, 40));
  EXPECT_LT(compound.channel_power, 0.5);
  // Scheme 5 with its reference: the same, with the true gains and reference.
  const auto tracking =
      simulate_closed_loop(fig5, si,
                           sensor(Scheme::tracking, SensorCode::linear, Scaling::worst_case,
                                  PxRecursion::oracle, 4096, 40));
  EXPECT_NEAR(tracking.channel_power, 1.0, 0.03);
}

TEST(SensorPowerRecursion, CurrentStepLiesBetweenCompoundAndOracle) {
  // At worst-case scaling the assumed gain is below the true one, so P_X is overstated: by one
  // step's error (current_step) or by every step's, compounded (compound). The channel power
  // orders the other way round.
  auto power = [](PxRecursion recursion) {
    SimulationOptions o =
        sensor(Scheme::uncertain, SensorCode::linear, Scaling::worst_case, recursion, 1024, 40);
    o.control_weight_range = FactorRange{5.0 / 3, 15.0};  // the authors' Fig. 4 range
    return simulate_closed_loop(fig4, si, o).channel_power;
  };
  const double compound = power(PxRecursion::compound);
  const double current = power(PxRecursion::current_step);
  const double oracle = power(PxRecursion::oracle);
  EXPECT_LT(compound, current);
  EXPECT_LT(current, oracle);
}

}  // namespace
