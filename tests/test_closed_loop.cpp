// The closed-loop Monte Carlo (simulate/closed_loop.hpp) against its deterministic prediction:
// the expected running cost against optimize::horizon_costs, Schemes 1, 2 and 4 (linear code)
// within Monte Carlo error of their exact expected costs, Scheme 3 through its linear limit equal
// to Scheme 2 draw for draw, Theorem 1's approximation for the paper's encoder, determinism over
// threads and calls, Schemes 4-5 at Fig. 5 (finite, two-sided cheapest), the scheme traits, and
// bad options with the parameter errors that name them. The fast
// build (default) runs four plant setups; the slow one (MODJSCC_SLOW_TESTS) seven, with four times
// the runs.

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "modjscc/core/control_cost.hpp"
#include "modjscc/core/encoder.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/riccati.hpp"
#include "modjscc/optimize/horizon.hpp"
#include "modjscc/simulate/closed_loop.hpp"
#include "modjscc/simulate/expected_cost.hpp"

namespace {

using modjscc::ControlSetup;
using modjscc::ModuloEncoder;
using modjscc::Representative;
using modjscc::SiModel;
using modjscc::simulate::Scaling;
using modjscc::simulate::Scheme;
using modjscc::simulate::SensorCode;
using modjscc::simulate::simulate_closed_loop;
using modjscc::simulate::SimulationOptions;
using modjscc::simulate::SimulationResult;

#if MODJSCC_SLOW_TESTS
constexpr int monte_carlo_runs = 1 << 16;
#else
constexpr int monte_carlo_runs = 1 << 14;
#endif
constexpr int monte_carlo_horizon = 200;

// The paper's Fig. 3 plant (lambda 2, sigma_W^2 1, SNR 6 dB, q 5, r 1) and its modulo tuple, a
// centroid encoder; Fig. 5 is the same plant at 9 dB.
const ControlSetup fig3(2.0, 1.0, std::pow(10.0, 0.6), 5.0, 1.0);
const ControlSetup fig5(2.0, 1.0, std::pow(10.0, 0.9), 5.0, 1.0);
const ModuloEncoder paper_encoder(0.75, -1.18, 3.2, Representative::centroid);

struct LoopCase {
  std::string name;
  ControlSetup setup;
  SiModel si;
};

std::vector<LoopCase> loop_cases() {
  std::vector<LoopCase> cases{
      {"Fig. 3, sigma_Z^2 = 1/8", fig3, SiModel::sensor_noise(0.125)},
      {"Fig. 3, rho_c = 0.9", fig3, SiModel::correlation(0.9)},
      {"lambda 1.5, 10 dB, sigma_Z^2 = 0.5", ControlSetup(1.5, 1.0, 10.0, 5.0, 1.0),
       SiModel::sensor_noise(0.5)},
      {"stable lambda 0.9, 0 dB, sigma_W^2 2, q 1, r 3, sigma_Z^2 = 1",
       ControlSetup(0.9, 2.0, 1.0, 1.0, 3.0), SiModel::sensor_noise(1.0)},
  };
#if MODJSCC_SLOW_TESTS
  cases.push_back({"lambda 1.5, 10 dB, rho_c = 0.7", ControlSetup(1.5, 1.0, 10.0, 5.0, 1.0),
                   SiModel::correlation(0.7)});
  cases.push_back({"lambda 3, 15 dB, q 2, r 0.5, sigma_Z^2 = 0.1",
                   ControlSetup(3.0, 1.0, std::pow(10.0, 1.5), 2.0, 0.5),
                   SiModel::sensor_noise(0.1)});
  cases.push_back({"Fig. 5, rho_c = 0.9", fig5, SiModel::correlation(0.9)});
#endif
  return cases;
}

SimulationOptions options_for(Scheme scheme, int runs, int horizon, std::uint64_t seed = 1) {
  SimulationOptions o;
  o.scheme = scheme;
  o.runs = runs;
  o.horizon = horizon;
  o.seed = seed;
  return o;
}

std::string scientific(double value) {
  std::ostringstream out;
  out.precision(3);
  out << std::scientific << value;
  return out.str();
}

// Scheme 1's or Scheme 2's Kalman recursion written out: P_{1|0} = sigma_W^2, P_{t|t} from the
// scheme's SDR (docs/control.md), P_{t+1|t} = lambda^2 P_{t|t} + sigma_W^2.
struct Recursion {
  std::vector<double> predicted, filtered;
};
Recursion kalman_recursion(const ControlSetup& setup, const SiModel& si, Scheme scheme,
                           int horizon) {
  Recursion r;
  double p = setup.sigma_w2();
  for (int t = 0; t < horizon; ++t) {
    const double pz = si.noise_power(p);
    const double filtered = scheme == Scheme::two_sided ? p * pz / (p + pz) / (1 + setup.snr())
                                                        : p / (1 + setup.snr() + p / pz);
    r.predicted.push_back(p);
    r.filtered.push_back(filtered);
    p = setup.lambda() * setup.lambda() * filtered + setup.sigma_w2();
  }
  return r;
}

// L_1..L_T of the horizon-T problem.
std::vector<double> horizon_gains(const ControlSetup& setup, int horizon) {
  return modjscc::finite_horizon_riccati(setup.lambda(),
                                         std::vector<double>(horizon + 1, setup.q()),
                                         std::vector<double>(horizon, setup.r()))
      .L;
}

TEST(ExpectedRunningCost, AtTheHorizonIsTheHorizonCostOfOptimize) {
  // Two derivations of Jbar_T: the forward second moments of expected_running_cost against
  // the S-weighted sum of optimize::horizon_costs. The latter also solves Scheme 3's steady
  // state, which is not under test: a small search budget keeps it cheap.
  modjscc::optimize::EncoderSearchOptions cheap;
  cheap.global_evaluations = 20;
  cheap.local_evaluations = 20;
  cheap.polish_starts = 1;
  constexpr int longest = 40;
  double worst = 0;
  for (const SiModel& si : {SiModel::sensor_noise(0.125), SiModel::correlation(0.9)}) {
    const auto horizon_costs = modjscc::optimize::horizon_costs(
        fig3, si, longest, modjscc::optimize::CoefficientSchedule::fixed, cheap);
    for (Scheme scheme : {Scheme::two_sided, Scheme::linear}) {
      const std::vector<double>& want =
          scheme == Scheme::two_sided ? horizon_costs.two_sided : horizon_costs.linear;
      for (int horizon : {1, 2, 7, longest}) {
        SCOPED_TRACE(si.describe() + ", " + modjscc::simulate::to_string(scheme) + ", T " +
                     std::to_string(horizon));
        const Recursion r = kalman_recursion(fig3, si, scheme, horizon);
        const std::vector<double> got = modjscc::simulate::expected_running_cost(
            fig3, horizon_gains(fig3, horizon), r.predicted, r.filtered);
        ASSERT_EQ(got.size(), static_cast<std::size_t>(horizon));
        EXPECT_NEAR(got.back(), want[horizon - 1], 1e-12 * want[horizon - 1]);
        worst = std::max(worst, std::abs(got.back() / want[horizon - 1] - 1));
        // The simulator's prediction is this same computation on its own recursion.
        const SimulationResult sim =
            simulate_closed_loop(fig3, si, options_for(scheme, 2, horizon));
        ASSERT_EQ(sim.predicted_cost.size(), static_cast<std::size_t>(horizon));
        for (int t = 0; t < horizon; ++t)
          EXPECT_NEAR(sim.predicted_cost[t], got[t], 1e-14 * got[t]) << "t " << t + 1;
        EXPECT_NEAR(sim.predicted_cost.back(), want[horizon - 1], 1e-12 * want[horizon - 1]);
      }
    }
  }
  RecordProperty("max_relative_deviation", scientific(worst));
}

TEST(ExpectedRunningCost, RejectsMismatchedLengths) {
  // A programming error, not bad input: std::logic_error, and not the faces' invalid_argument.
  auto expect_logic_error = [](const std::vector<double>& gains,
                               const std::vector<double>& predicted,
                               const std::vector<double>& filtered) {
    try {
      modjscc::simulate::expected_running_cost(fig3, gains, predicted, filtered);
      ADD_FAILURE() << "nothing thrown";
    } catch (const std::invalid_argument& error) {
      ADD_FAILURE() << "an invalid_argument: " << error.what();
    } catch (const std::logic_error&) {
    }
  };
  expect_logic_error({}, {}, {});
  expect_logic_error({1.0, 1.0}, {1.0}, {0.5, 0.5});
}

// |simulated - predicted| at t = T in standard errors, and the unit channel power: A_t is
// N(0, 1) at every step, so the mean of A_t^2 over R runs and T steps has sd sqrt(2/(R T)) for
// independent steps; A_t and A_{t+1} correlate (at most ~0.3 here, the state power's
// closed-loop correlation in Scheme 4), which inflates that by less than 1.25: 4 such sigma.
double expect_predicted(const SimulationResult& r, int runs, int horizon, bool unit_power) {
  EXPECT_EQ(r.cost_mean.size(), static_cast<std::size_t>(horizon));
  EXPECT_EQ(r.cost_stderr.size(), static_cast<std::size_t>(horizon));
  EXPECT_EQ(r.predicted_cost.size(), static_cast<std::size_t>(horizon)) << r.prediction;
  if (r.predicted_cost.size() != static_cast<std::size_t>(horizon)) return 0;
  const double deviation = (r.cost_mean.back() - r.predicted_cost.back()) / r.cost_stderr.back();
  EXPECT_LT(std::abs(deviation), 3.0)
      << "simulated " << r.cost_mean.back() << " +- " << r.cost_stderr.back() << ", predicted "
      << r.predicted_cost.back();
  if (unit_power) {
    EXPECT_NEAR(r.channel_power, 1.0, 4 * 1.25 * std::sqrt(2.0 / runs / horizon));
  }
  return deviation;
}

TEST(ClosedLoop, Schemes1And2SimulateToTheirExactExpectedCost) {
  double worst = 0, worst_power = 0;
  std::ostringstream out;
  out.precision(3);
  // A seed per (setup, scheme): with one seed the checks would share their draws.
  std::uint64_t seed = 100;
  for (const LoopCase& c : loop_cases()) {
    for (Scheme scheme : {Scheme::two_sided, Scheme::linear}) {
      SCOPED_TRACE(c.name + ", " + modjscc::simulate::to_string(scheme));
      const SimulationResult r = simulate_closed_loop(
          c.setup, c.si, options_for(scheme, monte_carlo_runs, monte_carlo_horizon, ++seed));
      EXPECT_NE(r.prediction.find("exact"), std::string::npos) << r.prediction;
      const double d = expect_predicted(r, monte_carlo_runs, monte_carlo_horizon, true);
      worst = std::max(worst, std::abs(d));
      worst_power = std::max(worst_power, std::abs(r.channel_power - 1));
      out << c.name << " " << modjscc::simulate::to_string(scheme) << ": " << d << " se; ";
    }
  }
  RecordProperty("deviations", out.str());
  RecordProperty("max_abs_deviation_in_stderr", std::to_string(worst));
  RecordProperty("max_channel_power_deviation", scientific(worst_power));
}

TEST(ClosedLoop, Scheme4WithKnownGainAndLinearCodeSimulatesToItsPrediction) {
  // gain_range {1, 1}: the sensor's power recursion runs on the true L_t, so P_{X_t} is the
  // state's true power and A_t has unit power; the linear decoder is the exact Kalman filter.
  std::uint64_t seed = 200;
  double worst = 0;
  for (const LoopCase& c : loop_cases()) {
    SCOPED_TRACE(c.name);
    SimulationOptions o =
        options_for(Scheme::uncertain, monte_carlo_runs, monte_carlo_horizon, ++seed);
    o.code = SensorCode::linear;
    o.scaling = Scaling::worst_case;
    o.gain_range = {1.0, 1.0};
    const SimulationResult r = simulate_closed_loop(c.setup, c.si, o);
    EXPECT_NE(r.prediction.find("exact"), std::string::npos) << r.prediction;
    worst =
        std::max(worst, std::abs(expect_predicted(r, monte_carlo_runs, monte_carlo_horizon, true)));
    // Not knowing the estimate costs something: above Scheme 2's exact cost.
    const SimulationResult scheme2 =
        simulate_closed_loop(c.setup, c.si, options_for(Scheme::linear, 2, monte_carlo_horizon));
    EXPECT_GT(r.predicted_cost.back(), scheme2.predicted_cost.back());
  }
  RecordProperty("max_abs_deviation_in_stderr", std::to_string(worst));
}

TEST(ClosedLoop, Scheme4WorstCaseScalingOverTheFig4RangeSimulatesToItsPrediction) {
  // L_t in [L/3, 3L]: the sensor scales for L/3, a power the state never reaches, so the
  // channel is under-used (E[A^2] < 1), and the prediction is still exact.
  SimulationOptions o = options_for(Scheme::uncertain, monte_carlo_runs, monte_carlo_horizon);
  o.code = SensorCode::linear;
  o.seed = 300;
  const SimulationResult r = simulate_closed_loop(fig3, SiModel::sensor_noise(0.125), o);
  RecordProperty("deviation_in_stderr",
                 std::to_string(expect_predicted(r, monte_carlo_runs, monte_carlo_horizon, false)));
  EXPECT_LT(r.channel_power, 1.0);
  RecordProperty("channel_power", scientific(r.channel_power));
}

TEST(ClosedLoop, Scheme3WithALinearEncoderIsScheme2DrawForDraw) {
  // ModuloEncoder(0, 1, 1e7) is f(x) = x wherever the source goes: the whole modulo path
  // (sensor, exact posterior, P/SDR by quadrature) must give Scheme 2's numbers from the same
  // streams, up to the SDR quadrature's 1e-10 tolerance and rounding.
  constexpr int runs = 1 << 12;
  double worst = 0;
  for (const SiModel& si : {SiModel::sensor_noise(0.125), SiModel::correlation(0.9)}) {
    SCOPED_TRACE(si.describe());
    SimulationOptions modulo = options_for(Scheme::modulo, runs, monte_carlo_horizon, 7);
    modulo.encoder = ModuloEncoder(0.0, 1.0, 1e7);
    const SimulationResult got = simulate_closed_loop(fig3, si, modulo);
    const SimulationResult want =
        simulate_closed_loop(fig3, si, options_for(Scheme::linear, runs, monte_carlo_horizon, 7));
    ASSERT_EQ(got.cost_mean.size(), want.cost_mean.size());
    ASSERT_EQ(got.predicted_cost.size(), want.predicted_cost.size());
    for (std::size_t t = 0; t < got.cost_mean.size(); ++t) {
      EXPECT_NEAR(got.cost_mean[t], want.cost_mean[t], 1e-9 * want.cost_mean[t]) << "t " << t + 1;
      EXPECT_NEAR(got.cost_stderr[t], want.cost_stderr[t], 1e-9 * want.cost_stderr[t]);
      EXPECT_NEAR(got.predicted_cost[t], want.predicted_cost[t], 1e-9 * want.predicted_cost[t]);
      worst = std::max(worst, std::abs(got.cost_mean[t] / want.cost_mean[t] - 1));
    }
    EXPECT_NEAR(got.channel_power, want.channel_power, 1e-9 * want.channel_power);
  }
  RecordProperty("max_relative_deviation", scientific(worst));
}

TEST(ClosedLoop, Scheme3WithThePaperEncoderIsNearTheorem1sPrediction) {
  // P_{t|t} = P_{t|t-1}/SDR treats the modulo estimate's error as Gaussian and orthogonal: an
  // approximation, not an exact cost. Measured (simulated - predicted) at 2^14 runs: +1.6 se
  // (sigma_Z^2 = 1/8) and +2.7 se (rho_c = 0.9); at 2^16: -0.4 and +3.5 se, i.e. at most 0.2%
  // (rho_c = 0.9). 1% is a quarter of the gap to Scheme 2 (4.5% and 11%).
  std::uint64_t seed = 400;
  std::ostringstream out;
  out.precision(3);
  for (const SiModel& si : {SiModel::sensor_noise(0.125), SiModel::correlation(0.9)}) {
    SCOPED_TRACE(si.describe());
    SimulationOptions o =
        options_for(Scheme::modulo, monte_carlo_runs, monte_carlo_horizon, ++seed);
    o.encoder = paper_encoder;
    const SimulationResult r = simulate_closed_loop(fig3, si, o);
    ASSERT_EQ(r.predicted_cost.size(), static_cast<std::size_t>(monte_carlo_horizon));
    EXPECT_NEAR(r.cost_mean.back(), r.predicted_cost.back(), 0.01 * r.predicted_cost.back());
    // The encoder's power at the unit-variance innovation, 1.020, give or take the MC error.
    EXPECT_NEAR(r.channel_power, 1.02, 0.02);
    out << si.describe() << ": "
        << (r.cost_mean.back() - r.predicted_cost.back()) / r.cost_stderr.back() << " se; ";
  }
  RecordProperty("deviations", out.str());
}

bool bitwise_equal(const SimulationResult& a, const SimulationResult& b) {
  return a.cost_mean == b.cost_mean && a.cost_stderr == b.cost_stderr &&
         a.predicted_cost == b.predicted_cost && a.channel_power == b.channel_power;
}

TEST(ClosedLoop, ResultsDependOnTheSeedOnlyNotOnThreadsOrCalls) {
  // Modulo paths with every stream in use (randomized scaling draws from the shared one), with
  // odd run counts so that the two threads' shares differ.
  std::vector<SimulationOptions> all;
  SimulationOptions o = options_for(Scheme::modulo, 301, 60, 42);
  o.encoder = paper_encoder;
  all.push_back(o);
  o.scheme = Scheme::uncertain;
  o.scaling = Scaling::randomized;
  all.push_back(o);
  o.scheme = Scheme::tracking;
  all.push_back(o);
  // Enough runs for several blocks, which are summed one after the other.
  all.push_back(options_for(Scheme::linear, 10001, 20, 42));
  const int threads = omp_get_max_threads();
  for (const SimulationOptions& options : all) {
    SCOPED_TRACE(modjscc::simulate::to_string(options.scheme));
    omp_set_num_threads(1);
    const SimulationResult one = simulate_closed_loop(fig3, SiModel::correlation(0.9), options);
    omp_set_num_threads(2);
    const SimulationResult two = simulate_closed_loop(fig3, SiModel::correlation(0.9), options);
    const SimulationResult again = simulate_closed_loop(fig3, SiModel::correlation(0.9), options);
    EXPECT_TRUE(bitwise_equal(one, two));
    EXPECT_TRUE(bitwise_equal(two, again));
    SimulationOptions other = options;
    other.seed = options.seed + 1;
    const SimulationResult reseeded = simulate_closed_loop(fig3, SiModel::correlation(0.9), other);
    EXPECT_NE(reseeded.cost_mean.back(), one.cost_mean.back());
    EXPECT_NE(reseeded.channel_power, one.channel_power);
  }
  omp_set_num_threads(threads);
}

TEST(ClosedLoop, ProgressCountsUpToTheRuns) {
  for (int runs : {37, 10000}) {  // one block of runs, and several
    SimulationOptions o = options_for(Scheme::linear, runs, 3);
    std::vector<long> done;
    o.progress = [&](long finished, long total) {
      EXPECT_EQ(total, runs);
      done.push_back(finished);
    };
    simulate_closed_loop(fig3, SiModel::correlation(0.9), o);
    ASSERT_FALSE(done.empty());
    EXPECT_TRUE(std::is_sorted(done.begin(), done.end()));
    EXPECT_GT(done.front(), 0);
    EXPECT_EQ(done.back(), runs);
  }
}

TEST(ClosedLoop, ResumingFromACheckpointGivesTheSameResult) {
  SimulationOptions o = options_for(Scheme::modulo, 10001, 20, 3);
  o.encoder = paper_encoder;
  std::vector<modjscc::simulate::SimulationCheckpoint> saved;
  o.checkpoint = [&](const modjscc::simulate::SimulationCheckpoint& c) { saved.push_back(c); };
  const SimulationResult full = simulate_closed_loop(fig3, SiModel::correlation(0.9), o);
  ASSERT_EQ(saved.size(), 10u);  // blocks of 1024 runs
  EXPECT_EQ(saved.back().runs_done(), 10001);
  o.checkpoint = nullptr;
  for (std::size_t k = 0; k < saved.size(); ++k) {
    o.resume = saved[k];
    EXPECT_TRUE(bitwise_equal(full, simulate_closed_loop(fig3, SiModel::correlation(0.9), o)))
        << "resumed after " << saved[k].runs_done() << " runs";
  }
  o.resume->folded.mean.pop_back();  // a checkpoint of another horizon
  EXPECT_THROW(simulate_closed_loop(fig3, SiModel::correlation(0.9), o), std::invalid_argument);
}

// The blocks' summaries, folded in block order, are the whole job's bit for bit, however the
// job is split into shares, and resuming a share gives its blocks again.
TEST(ClosedLoop, SharesMergeToTheWholeJobBitForBit) {
  SimulationOptions o = options_for(Scheme::uncertain, 5000, 15, 11);  // 5 blocks, the last short
  o.encoder = paper_encoder;
  o.scaling = modjscc::simulate::Scaling::randomized;
  const SimulationResult full = simulate_closed_loop(fig3, SiModel::correlation(0.9), o);
  for (long count : {1L, 2L, 3L, 5L}) {
    std::vector<std::vector<modjscc::simulate::RunSummary>> shares;
    for (long index = 1; index <= count; ++index) {
      o.shard = {index, count};
      shares.push_back(modjscc::simulate::simulate_share(fig3, SiModel::correlation(0.9), o));
    }
    std::vector<modjscc::simulate::RunSummary> blocks;
    for (std::size_t b = 0; b < 5; ++b) blocks.push_back(shares[b % count][b / count]);
    o.shard = {};
    o.resume = modjscc::simulate::merge_shares(o.runs, o.horizon, blocks);
    EXPECT_TRUE(bitwise_equal(full, simulate_closed_loop(fig3, SiModel::correlation(0.9), o)))
        << count << " shares";
    o.resume.reset();
  }
  // A share resumed from its checkpoints gives the same blocks.
  o.shard = {2, 2};
  std::vector<modjscc::simulate::SimulationCheckpoint> saved;
  o.checkpoint = [&](const modjscc::simulate::SimulationCheckpoint& c) { saved.push_back(c); };
  const auto blocks = modjscc::simulate::simulate_share(fig3, SiModel::correlation(0.9), o);
  o.checkpoint = nullptr;
  ASSERT_EQ(blocks.size(), 2u);  // blocks 1 and 3
  for (const auto& checkpoint : saved) {
    o.resume = checkpoint;
    const auto again = modjscc::simulate::simulate_share(fig3, SiModel::correlation(0.9), o);
    ASSERT_EQ(again.size(), 2u);
    for (std::size_t j = 0; j < 2; ++j) {
      EXPECT_EQ(again[j].mean, blocks[j].mean);
      EXPECT_EQ(again[j].squares, blocks[j].squares);
    }
  }
  // More shares than blocks, a share run as the whole job, and blocks of the wrong size.
  o.resume.reset();
  o.shard = {1, 6};
  EXPECT_THROW(modjscc::simulate::simulate_share(fig3, SiModel::correlation(0.9), o),
               modjscc::invalid_parameter);
  o.shard = {1, 2};
  EXPECT_THROW(simulate_closed_loop(fig3, SiModel::correlation(0.9), o),
               modjscc::invalid_parameter);
  EXPECT_THROW(modjscc::simulate::merge_shares(o.runs, o.horizon, blocks),
               modjscc::invalid_parameter);
}

// Folding blocks (Chan et al.) keeps the mean and the sample variance of all the runs: against
// two-pass sums over the same numbers.
TEST(RunSummary, AppendingBlocksGivesTheTwoPassMeanAndVariance) {
  std::vector<double> values;
  for (int i = 0; i < 3000; ++i) values.push_back(1e3 + std::sin(0.37 * i) + 1e-3 * (i % 17));
  modjscc::simulate::RunSummary all = modjscc::simulate::empty_summary(1);
  for (std::size_t first = 0; first < values.size(); first += 700) {
    modjscc::simulate::RunSummary block = modjscc::simulate::empty_summary(1);
    for (std::size_t i = first; i < std::min(values.size(), first + 700); ++i)
      block.add(&values[i], values[i]);
    all.append(block);
  }
  double mean = 0, squares = 0, power = 0;
  for (double v : values) mean += v / values.size();
  for (double v : values) squares += (v - mean) * (v - mean);
  for (double v : values) power += v;
  EXPECT_EQ(all.runs, 3000);
  EXPECT_NEAR(all.mean[0], mean, 1e-12 * mean);
  EXPECT_NEAR(all.squares[0], squares, 1e-9 * squares);
  EXPECT_NEAR(all.power_total, power, 1e-12 * power);
}

void expect_finite(const SimulationResult& r) {
  for (std::size_t t = 0; t < r.cost_mean.size(); ++t) {
    ASSERT_TRUE(std::isfinite(r.cost_mean[t])) << "t " << t + 1;
    ASSERT_TRUE(std::isfinite(r.cost_stderr[t])) << "t " << t + 1;
    ASSERT_GT(r.cost_stderr[t], 0.0) << "t " << t + 1;
  }
  EXPECT_TRUE(std::isfinite(r.channel_power));
}

TEST(ClosedLoop, Fig5UncertainAndTrackingSchemesRunAndTheTwoSidedSensorIsCheapest) {
  // The paper's Fig. 5 plant at 9 dB with rho_c = 0.9 and R = 10, both scalings: every scheme
  // gives finite costs, and the two-sided sensor (which knows everything) beats the state codes.
  // Measured at 2^14 runs, cost at T = 200 (+- 1 se): Scheme 4 linear 32.20 / 28.32 (0.03,
  // worst case / randomized), modulo 32.14 / 27.19 (0.03); Scheme 5's state part q X^2 + q eta^2
  // (which grows with T) about 4590 two-sided and 5510 for both state codes at worst-case
  // scaling (the caption's tuple at unit power, 2^16 runs, +- 13). The modulo code's edge over the
  // linear one is within ~2 se except for Scheme 4's randomized scaling, so it is not asserted:
  // the sensor's power recursion at L/3 grows as (lambda - L/3)^2 = 1.97 per step, and both
  // codes send almost nothing after the first steps (E[A^2] 0.01-0.13 over the horizon).
  constexpr int runs = 1 << 12;
  const SiModel si = SiModel::correlation(0.9);
  for (Scaling scaling : {Scaling::worst_case, Scaling::randomized}) {
    SCOPED_TRACE(scaling == Scaling::worst_case ? "worst-case scaling" : "randomized scaling");
    auto run = [&](Scheme scheme, SensorCode code) {
      SimulationOptions o = options_for(scheme, runs, monte_carlo_horizon);
      o.code = code;
      o.scaling = scaling;
      o.encoder = paper_encoder;
      o.reference = 10;
      const SimulationResult r = simulate_closed_loop(fig5, si, o);
      expect_finite(r);
      return r;
    };
    const SimulationResult two_sided = run(Scheme::tracking, SensorCode::two_sided);
    const SimulationResult linear = run(Scheme::tracking, SensorCode::linear);
    const SimulationResult modulo = run(Scheme::tracking, SensorCode::modulo);
    EXPECT_TRUE(two_sided.predicted_cost.empty());
    EXPECT_FALSE(two_sided.prediction.empty());
    auto below = [](const SimulationResult& a, const SimulationResult& b) {
      return a.cost_mean.back() + 3 * a.cost_stderr.back() <
             b.cost_mean.back() - 3 * b.cost_stderr.back();
    };
    EXPECT_TRUE(below(two_sided, linear))
        << two_sided.cost_mean.back() << " vs " << linear.cost_mean.back();
    EXPECT_TRUE(below(two_sided, modulo))
        << two_sided.cost_mean.back() << " vs " << modulo.cost_mean.back();
    // The two-sided sensor scales by the controller's own prediction: unit power.
    EXPECT_NEAR(two_sided.channel_power, 1.0,
                4 * 1.25 * std::sqrt(2.0 / runs / monte_carlo_horizon));
    const SimulationResult uncertain_linear = run(Scheme::uncertain, SensorCode::linear);
    const SimulationResult uncertain_modulo = run(Scheme::uncertain, SensorCode::modulo);
    EXPECT_TRUE(uncertain_modulo.predicted_cost.empty());
    EXPECT_EQ(uncertain_linear.predicted_cost.empty(), scaling == Scaling::randomized);
    EXPECT_LT(uncertain_linear.channel_power, 1.0);
    EXPECT_LT(uncertain_modulo.channel_power, 1.0);
  }
}

TEST(ClosedLoop, SchemeTraitsSayWhatEachSchemeRunsAndReads) {
  using modjscc::simulate::scheme_traits;
  using modjscc::simulate::SchemeTraits;
  struct Row {
    Scheme scheme;
    SensorCode code;  // asked for
    SensorCode runs;  // what the sensor runs
    bool innovation, uses_code, modulo, scaling, reference, reference_range, mse, prior,
        posterior_variance;
  };
  const SensorCode M = SensorCode::modulo, L = SensorCode::linear, T = SensorCode::two_sided;
  const std::vector<Row> rows{
      // Schemes 1-3 fix their code whatever is asked.
      {Scheme::two_sided, M, T, true, false, false, false, false, false, false, false, false},
      {Scheme::linear, T, L, true, false, false, false, false, false, false, false, false},
      {Scheme::modulo, L, M, true, false, true, false, false, false, true, false, false},
      {Scheme::uncertain, L, L, false, true, false, true, false, false, false, true, false},
      {Scheme::uncertain, M, M, false, true, true, true, false, false, false, true, true},
      {Scheme::tracking, T, T, true, true, false, false, true, false, false, false, false},
      {Scheme::tracking, L, L, false, true, false, true, true, true, false, true, false},
      {Scheme::tracking, M, M, false, true, true, true, true, true, false, true, true},
  };
  for (const Row& row : rows) {
    SCOPED_TRACE(modjscc::simulate::to_string(row.scheme) + " code " +
                 std::to_string(static_cast<int>(row.code)));
    const SchemeTraits traits = scheme_traits(row.scheme, row.code);
    EXPECT_EQ(traits.code, row.runs);
    EXPECT_EQ(traits.sends_innovation, row.innovation);
    EXPECT_EQ(traits.uses_code, row.uses_code);
    EXPECT_EQ(traits.uses_modulo_code, row.modulo);
    EXPECT_EQ(traits.uses_scaling, row.scaling);
    EXPECT_EQ(traits.uses_reference, row.reference);
    EXPECT_EQ(traits.uses_reference_range, row.reference_range);
    EXPECT_EQ(traits.uses_mse_update, row.mse);
    EXPECT_EQ(traits.uses_decoder_prior, row.prior);
    EXPECT_EQ(traits.filters_with_posterior_variance, row.posterior_variance);
    SimulationOptions o = options_for(row.scheme, 2, 1);
    o.code = row.code;
    EXPECT_EQ(scheme_traits(o).code, row.runs);
  }
}

// The parameters a parameter_error of type Error thrown by `call` names.
template <class Error, class Call>
std::vector<std::string> names_thrown(Call&& call) {
  try {
    call();
  } catch (const Error& error) {
    return error.names();
  } catch (const std::exception& error) {
    ADD_FAILURE() << "another error: " << error.what();
    return {};
  }
  ADD_FAILURE() << "nothing thrown";
  return {};
}

TEST(ClosedLoop, BadOptionsRaiseTheParameterErrorThatNamesThem) {
  const SiModel si = SiModel::correlation(0.9);
  using Names = std::vector<std::string>;
  const Names coefficients{"alpha", "beta", "delta"};
  for (Scheme scheme : {Scheme::modulo, Scheme::uncertain, Scheme::tracking}) {
    const SimulationOptions o = options_for(scheme, 16, 10);  // the modulo code, no encoder
    EXPECT_EQ(names_thrown<modjscc::missing_parameter>([&] { simulate_closed_loop(fig3, si, o); }),
              coefficients);
  }
  SimulationOptions o = options_for(Scheme::uncertain, 16, 10);
  o.code = SensorCode::two_sided;
  const Names both{"encoder", "scheme"};
  EXPECT_EQ(
      names_thrown<modjscc::conflicting_parameters>([&] { modjscc::simulate::scheme_traits(o); }),
      both);
  EXPECT_EQ(
      names_thrown<modjscc::conflicting_parameters>([&] { simulate_closed_loop(fig3, si, o); }),
      both);
  auto invalid = [&](const SimulationOptions& bad) {
    return names_thrown<modjscc::invalid_parameter>([&] { simulate_closed_loop(fig3, si, bad); });
  };
  o = options_for(Scheme::linear, 1, 10);
  EXPECT_EQ(invalid(o), Names{"runs"});
  o = options_for(Scheme::linear, 16, 100001);
  EXPECT_EQ(invalid(o), Names{"horizon"});
  o = options_for(Scheme::linear, 16, 10);
  o.gain_range = {2.0, 1.0};
  EXPECT_EQ(invalid(o), Names{"gain_range"});
  o.gain_range = {1.0, 2.0};
  o.reference_range = {std::numeric_limits<double>::infinity(), 2.0};
  EXPECT_EQ(invalid(o), Names{"reference_range"});
  o.reference_range = {1.0, 2.0};
  o.reference = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(invalid(o), Names{"reference"});
}

TEST(ClosedLoop, RejectsBadOptions) {
  const SiModel si = SiModel::correlation(0.9);
  auto expect_rejected = [&](SimulationOptions o, const std::string& what) {
    EXPECT_THROW(simulate_closed_loop(fig3, si, o), std::invalid_argument) << what;
  };
  SimulationOptions o = options_for(Scheme::linear, 16, 10);
  for (int runs : {0, 1, -5}) {
    o.runs = runs;
    expect_rejected(o, "runs " + std::to_string(runs));
  }
  o = options_for(Scheme::linear, 16, 0);
  expect_rejected(o, "horizon 0");
  o = options_for(Scheme::uncertain, 16, 10);
  o.code = SensorCode::linear;
  o.gain_range = {3.0, 1.0 / 3};
  expect_rejected(o, "inverted gain_range");
  o.gain_range = {0.0, 3.0};
  expect_rejected(o, "gain_range.low 0");
  o.gain_range = {-1.0, 3.0};
  expect_rejected(o, "gain_range.low negative");
  o.gain_range = {1.0, 1.0};
  o.reference_range = {1.0, -1.0};
  expect_rejected(o, "reference_range.high negative");
  o.reference_range = {2.0, 1.0};
  expect_rejected(o, "inverted reference_range");
  o = options_for(Scheme::modulo, 16, 10);
  expect_rejected(o, "Scheme 3 without an encoder");
  o = options_for(Scheme::uncertain, 16, 10);
  o.code = SensorCode::modulo;
  expect_rejected(o, "Scheme 4's modulo code without an encoder");
  // The valid neighbours of the rejected options run.
  o.code = SensorCode::linear;
  EXPECT_NO_THROW(simulate_closed_loop(fig3, si, o));
  EXPECT_NO_THROW(simulate_closed_loop(fig3, si, options_for(Scheme::linear, 2, 1)));
}

}  // namespace
