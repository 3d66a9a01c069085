// Riccati, steady states and the Theorem 1 / Theorem 2 costs against the reference values of
// docs/control.md (the paper's Fig. 3 setup), the recursions they solve, and bad input.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "modjscc/core/closed_forms.hpp"
#include "modjscc/core/control_cost.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/riccati.hpp"

namespace {

using modjscc::ControlSetup;
using modjscc::SiModel;
using modjscc::SteadyState;

// lambda = 2, sigma_W^2 = 1, SNR = 6 dB, q = 5, r = 1.
const ControlSetup fig3(2.0, 1.0, std::pow(10.0, 0.6), 5.0, 1.0);

void expect_relative(double value, double expected, double tolerance = 1e-9) {
  EXPECT_NEAR(value, expected, tolerance * std::abs(expected));
}

TEST(Riccati, SteadyStateMatchesTheReference) {
  const auto riccati = modjscc::steady_state_riccati(2.0, 5.0, 1.0);
  expect_relative(riccati.S, 4 + std::sqrt(21.0), 1e-15);
  expect_relative(riccati.L, 1.7912878475);
  // It solves the Riccati equation.
  expect_relative(riccati.S, 5 + 4 * riccati.S / (riccati.S + 1), 1e-15);
}

TEST(Riccati, FiniteHorizonConvergesToTheSteadyState) {
  const std::vector<double> q(201, 5.0), r(200, 1.0);
  const auto schedule = modjscc::finite_horizon_riccati(2.0, q, r);
  ASSERT_EQ(schedule.S.size(), 201u);
  EXPECT_EQ(schedule.S[200], 5.0);
  expect_relative(schedule.S[0], 4 + std::sqrt(21.0), 1e-14);
  expect_relative(schedule.L[0], 1.7912878475);
  EXPECT_THROW(modjscc::finite_horizon_riccati(2.0, {1.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(modjscc::finite_horizon_riccati(2.0, {1.0, 1.0}, {0.0}), std::invalid_argument);
}

TEST(SteadyState, SensorNoiseModelMatchesTheReference) {
  const SiModel si = SiModel::sensor_noise(0.125);
  const SteadyState both = modjscc::two_sided_steady_state(fig3, si);
  expect_relative(both.P, 1.0900532965);
  expect_relative(both.rho, 0.8971238543);
  expect_relative(both.sdr, 48.4181407669);
  expect_relative(both.cost, 9.2748092408);
  const SteadyState linear = modjscc::linear_steady_state(fig3, si);
  expect_relative(linear.P, 1.3414990317);
  expect_relative(linear.sdr, 15.7130639590);
  expect_relative(linear.cost, 11.2076554514);
}

TEST(SteadyState, CorrelationModelMatchesTheFig3Levels) {
  const SiModel si = SiModel::correlation(0.9);
  const double snr = std::pow(10.0, 0.6);
  const SteadyState both = modjscc::two_sided_steady_state(fig3, si);
  expect_relative(both.sdr, (1 + snr) / 0.19);
  expect_relative(both.cost, 9.96660054780643);  // docs/control.md: 9.96660 (9.99 dB)
  EXPECT_NEAR(10 * std::log10(both.cost), 9.99, 5e-3);
  const SteadyState linear = modjscc::linear_steady_state(fig3, si);
  expect_relative(linear.sdr, 1 + snr + 0.81 / 0.19);
  expect_relative(linear.cost, 14.4457299480179);
  EXPECT_NEAR(10 * std::log10(linear.cost), 11.60, 5e-3);
}

TEST(SteadyState, GenericSolverAgreesWithTheClosedFormsAndSubstitutes) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int i = 0; i < 200; ++i) {
    const ControlSetup setup(0.5 + 2.5 * unit(rng), 0.1 + 2 * unit(rng),
                             std::pow(10.0, (-5 + 35 * unit(rng)) / 10), 10 * unit(rng),
                             0.1 + 9.9 * unit(rng));
    const SiModel si = SiModel::sensor_noise(std::pow(10.0, -3 + 4 * unit(rng)));
    for (bool two_sided : {true, false}) {
      const double snr = setup.snr();
      auto sdr = [&](double s2) { return two_sided ? (1 + snr) * (1 + 1 / s2) : 1 + snr + 1 / s2; };
      SteadyState closed;
      try {
        closed = two_sided ? modjscc::two_sided_steady_state(setup, si)
                           : modjscc::linear_steady_state(setup, si);
      } catch (const modjscc::no_steady_state&) {
        continue;
      }
      const SteadyState solved = modjscc::scheme_steady_state(setup, si, sdr);
      expect_relative(solved.P, closed.P, 1e-12);
      // Substitution: P = lambda^2 P/SDR(P) + sigma_W^2.
      const double lambda2 = setup.lambda() * setup.lambda();
      expect_relative(closed.P, lambda2 * closed.P / closed.sdr + setup.sigma_w2(), 1e-12);
    }
    // The benchmark's cost is below the linear scheme's.
    EXPECT_LE(modjscc::two_sided_steady_state(setup, si).cost,
              modjscc::linear_steady_state(setup, si).cost * (1 + 1e-12));
  }
}

TEST(SteadyState, NoBoundWhenTheChannelCannotStabilize) {
  // SDR = (1 + SNR)/(1 - rho_c^2) below lambda^2: no steady state.
  const ControlSetup weak(5.0, 1.0, 0.5, 1.0, 1.0);
  try {
    modjscc::two_sided_steady_state(weak, SiModel::correlation(0.5));
    ADD_FAILURE() << "no error";
  } catch (const modjscc::no_steady_state& e) {
    EXPECT_NE(std::string(e.what()).find("lambda^2 = 25"), std::string::npos) << e.what();
  }
}

TEST(SteadyState, BadInputNamesTheParameter) {
  auto named = [](auto make, const std::string& name) {
    try {
      make();
      ADD_FAILURE() << "no error for " << name;
    } catch (const modjscc::invalid_parameter& e) {
      EXPECT_EQ(e.name(), name);
    }
  };
  named([] { ControlSetup(2, 1, 4, -1, 1); }, "q");
  named([] { ControlSetup(2, 1, 4, 1, 0); }, "r");
  named([] { ControlSetup(2, 0, 4, 1, 1); }, "sigma_w2");
  named([] { ControlSetup(NAN, 1, 4, 1, 1); }, "lambda");
  named([] { ControlSetup(2, 1, -4, 1, 1); }, "snr");
  named([] { SiModel::sensor_noise(0); }, "sigma_z2");
  named([] { SiModel::correlation(1); }, "si_correlation");
}

}  // namespace

namespace {

TEST(VectorRiccati, ReducesToTheScalarOneAndSolvesTheEquation) {
  // Only the plant state costs and the integrator is cut off: the scalar solution.
  Eigen::Matrix2d A;
  A << 2, 0, 0, 0;
  Eigen::Matrix2d Q = Eigen::Matrix2d::Zero();
  Q(0, 0) = 5;
  const auto vector = modjscc::steady_state_riccati(A, Eigen::Vector2d(1, 0), Q, 1.0);
  const auto scalar = modjscc::steady_state_riccati(2.0, 5.0, 1.0);
  EXPECT_NEAR(vector.S(0, 0), scalar.S, 1e-12 * scalar.S);
  EXPECT_NEAR(vector.L(0), scalar.L, 1e-12 * scalar.L);
  // The integral-action model: S is a fixed point of the step, symmetric, positive definite.
  const Eigen::Matrix2d F = modjscc::integral_action_dynamics(1.5);
  const Eigen::Vector2d B = modjscc::integral_action_input();
  Eigen::Matrix2d W;
  W << 1, 0, 0, 0.5;
  const auto tracking = modjscc::steady_state_riccati(F, B, W, 0.3);
  const auto again = modjscc::riccati_step(F, B, W, 0.3, tracking.S);
  EXPECT_LT((again.S - tracking.S).cwiseAbs().maxCoeff(), 1e-11 * tracking.S.norm());
  EXPECT_EQ(tracking.S(0, 1), tracking.S(1, 0));
  EXPECT_GT(tracking.S.determinant(), 0);
  // The closed loop A - B L is stable.
  const Eigen::Matrix2d closed = F - B * tracking.L;
  EXPECT_LT(closed.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
}

TEST(VectorRiccati, SIsExactlySymmetric) {
  // A case the fuzzer found (S was assigned from an expression of its own transpose).
  Eigen::Matrix2d A;
  A << 2.771236955473932, -2.471649257163188, -2.88, -0.904;
  const auto s =
      modjscc::steady_state_riccati(A, Eigen::Vector2d(1.1939287730811352, 1.9297618257292735),
                                    0.0753915314402765 * Eigen::Matrix2d::Identity(), 0.0604);
  EXPECT_EQ(s.S(0, 1), s.S(1, 0));
}

TEST(VectorRiccati, AnUnstabilizablePairHasNoSteadyState) {
  // The second state grows by 3 per step out of the input's reach: S overflows, and the
  // solver says so instead of returning NaN.
  Eigen::Matrix2d A;
  A << 2, 0, 0, 3;
  EXPECT_THROW(
      modjscc::steady_state_riccati(A, Eigen::Vector2d(1, 0), Eigen::Matrix2d::Identity(), 1.0),
      std::domain_error);
}

}  // namespace
