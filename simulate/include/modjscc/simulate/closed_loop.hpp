#pragma once
/// \file
/// Closed-loop Monte Carlo of Schemes 1-5 (docs/schemes.md, paper Secs. IV-VI): R independent runs
/// of T steps of plant, SI, sensor, channel and controller, averaged into the running cost Jbar_t
/// with its standard error, next to the deterministic prediction where one exists.
///
/// Each run draws from its own streams (random_streams.hpp) and runs are summed in run order,
/// so the output is byte-identical for any number of OpenMP threads.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "modjscc/core/control_cost.hpp"
#include "modjscc/core/encoder.hpp"
#include "modjscc/core/shard.hpp"
#include "modjscc/simulate/factor_range.hpp"
#include "modjscc/simulate/run_summary.hpp"

namespace modjscc::simulate {

/// The scheme the sensor and controller run.
enum class Scheme {
  two_sided,  ///< Scheme 1: the sensor sees the SI too (the benchmark)
  linear,     ///< Scheme 2: linear, SI at the controller only
  modulo,     ///< Scheme 3: modulo, perfect feedback of the controller's estimate
  uncertain,  ///< Scheme 4: a sensor without q, r, U_{t-1} or the controller's estimate
  tracking,   ///< Scheme 5: integral action tracking a reference R_t unknown to the sensor
};
/// What the sensor of Schemes 4-5 sends: the modulo code, its linear counterpart
/// (Delta -> infinity), or (Scheme 5 only, the benchmark of Fig. 5) the two-sided innovation.
enum class SensorCode { modulo, linear, two_sided };
/// How the sensor of Schemes 4-5 picks the L_t (and R_t) of its power recursion.
enum class Scaling {
  worst_case,  ///< L_t = L_min (and R_t = R_max): the largest transmit power
  randomized,  ///< uniform draws on the ranges, from a stream sensor and controller share
};
/// Scheme 3's update of P_{t|t}.
enum class MseUpdate {
  sdr,  ///< P_{t|t-1} / SDR of the modulo code (the scheme as the paper states it)
  /// the linear scheme's P_{t|t} times 10^(-1/20), i.e. lowered by 0.5 dB (the authors' code;
  /// 10^(-1/20) is 1 dB on an amplitude's 20 log10 scale, applied here to a variance)
  linear_minus_1db,
};
/// Which P_{X_t} the sensor of Schemes 4-5 scales by (its power recursion, docs/schemes.md, run
/// with the gain L' and reference R' it assumes).
enum class PxRecursion {
  compound,      ///< the paper's equation read literally: P_X from the sensor's own previous P_X
  current_step,  ///< the assumed L', R' for this step only, from the true past E[X_{t-1}^2]
  oracle,        ///< the true E[X_t^2] (the true gains and reference): a benchmark, no sensor
};
/// The prior of the Scheme 4-5 decoder.
enum class DecoderPrior {
  prediction,   ///< N(Xhat_{t|t-1}, P_{t|t-1}) (the scheme as the paper states it)
  state_power,  ///< N(0, P_{X_t}), ignoring the controller's prediction (the authors' code)
};

/// The shortcuts the authors' code for Figs. 4-5 took (docs/paper-differences.md), each a switch of
/// its own so that a curve can be drawn as published, one shortcut at a time, or as the paper
/// states the scheme (every default). Which schemes read which switch: scheme_traits().
enum class FirstState {
  plant_noise,  ///< X_1 = W_0 (the paper's X_0 = 0)
  zero,         ///< X_1 = 0 (Fig. 4's code: its running cost starts with a nearly free step)
};
enum class SiNoise {
  prediction,   ///< model (b)'s SI noise s2 P_{t|t-1} (the scheme as stated)
  state_power,  ///< s2 P_{X_t} (Figs. 4-5's code scaled the SI with the sensor's power)
};
/// The P_{t|t} of the modulo code sending the state (Schemes 4-5), for the sensor's power
/// recursion and the controller's next prediction.
enum class ModuloMse {
  posterior,         ///< the decoder's exact posterior variance (the scheme as stated)
  constant,          ///< 10^(-1/20) (1 - rho^2)/(1 + (1 - rho^2) SNR) sigma_W^2 (Fig. 4's code)
  linear_minus_1db,  ///< the linear code's MSE without SI, 1/(1/P_{t|t-1} + SNR/P_X), times
                     ///< 10^(-1/20), i.e. lowered by 0.5 dB (Fig. 5's code)
};
/// What the controller's decoder gets as SI.
enum class DecoderSi {
  real,       ///< Y_t = X_t + Z_t
  none,       ///< no SI (Fig. 5's code for the linear code and the two-sided benchmark)
  synthetic,  ///< modulo code: X_t plus independent noise P_X P/(P_X - P), P = P_{t|t-1}, i.e.
              ///< rho_s X_t/sqrt(P_X) + sqrt(1 - rho_s^2) N(0, 1) with rho_s = sqrt(1 - P/P_X)
              ///< (Fig. 5's code)
};
/// The reference R' in the sensor's power model of Scheme 5.
enum class ReferenceAtSensor {
  range,  ///< from reference_range, like the gain (the scheme as stated)
  known,  ///< the true R_t (Fig. 5's code)
};
/// The stage cost Scheme 5 reports.
enum class TrackingCost {
  /// z_t^T Q z_t = q X_t^2 + q eta_t^2 of the augmented state z = (X, eta), Q = q I: the state
  /// part of the cost the controller minimizes, which the paper says its Fig. 5 plots
  augmented_state,
  /// q (X_t - R_t)^2, the tracking error alone (an option; the paper does not design for it)
  tracking_error,
  state_and_control,  ///< q X_t^2 + r U_t^2 (what Fig. 5's code plotted)
};
/// Scheme 5's integral state eta_1 and its estimate at the loop's first step (t = 1, where
/// X_1 = W_0), known to sensor and controller.
enum class EtaStart {
  reference,  ///< eta_1 = etahat_1 = R: the paper's eta_0 = etahat_0 = R_0 (Fig. 5's code too)
  zero,       ///< eta_1 = etahat_1 = 0
};
/// Who shares the randomized scaling's draws.
enum class Draw {
  per_run,  ///< each run draws its own L'_t (sensor and controller of that run share them)
  shared,   ///< one draw per step for all runs (the authors' code)
};
struct Shortcuts {
  FirstState first_state = FirstState::plant_noise;
  SiNoise si_noise = SiNoise::prediction;  ///< state-sending schemes
  /// The linear code's P_{t|t} (state-sending) times this, in the filter and the power
  /// recursion (Fig. 4's code: 10^(-2.85/20)); in (0, 100].
  double linear_mse_factor = 1;
  ModuloMse modulo_mse = ModuloMse::posterior;  ///< state-sending modulo code
  /// The sensor sends X_t / sqrt(power_factor P_X) and the decoder takes that normalization
  /// (Fig. 5's code: 0.925 linear, 1.65 modulo); in (0, 100].
  double power_factor = 1;
  ReferenceAtSensor reference_at_sensor = ReferenceAtSensor::range;  ///< Scheme 5, state-sending
  DecoderSi decoder_si = DecoderSi::real;
  TrackingCost tracking_cost = TrackingCost::augmented_state;  ///< Scheme 5
  EtaStart eta_start = EtaStart::reference;                    ///< Scheme 5
  Draw draw = Draw::per_run;                                   ///< randomized scaling
  /// True when any switch differs from the scheme as stated.
  bool any() const;
};

/// "two-sided", "linear", "modulo", "uncertain" or "tracking".
std::string to_string(Scheme scheme);

/// The accumulated state of a job, or of a shard of one, after some runs: enough to continue a
/// killed job to the same bytes (runs are summed in run order within fixed blocks of
/// summary_block_runs, so where the job stopped does not matter).
struct SimulationCheckpoint {
  /// The whole job: its completed blocks, folded in block order (empty for a share).
  RunSummary folded;
  /// A share (simulate_share): each of its completed blocks on its own, in block order.
  std::vector<RunSummary> blocks;
  /// The block in progress (no runs between blocks).
  RunSummary current;

  /// The runs summed in, of the job or of the shard's share.
  long runs_done() const;
};

/// How often a job with SimulationOptions::target_stderr checks it: after every this many runs.
constexpr long target_check_runs = 256;

/// What to simulate beyond the plant, cost and SI model. Every scheme reads scheme, runs,
/// horizon, seed, progress, checkpoint and resume; which of the other fields a scheme reads,
/// scheme_traits() says (a field it does not read is ignored, but still validated).
struct SimulationOptions {
  Scheme scheme = Scheme::modulo;
  SensorCode code = SensorCode::modulo;   ///< Schemes 4-5 (SchemeTraits::uses_code)
  std::optional<ModuloEncoder> encoder;   ///< required where SchemeTraits::uses_modulo_code
  Scaling scaling = Scaling::worst_case;  ///< SchemeTraits::uses_scaling
  FactorRange gain_range{1.0 / 3, 3.0};   ///< L_t in [low L_t, high L_t] (uses_scaling)
  /// Instead of gain_range (uses_scaling): the sensor's gains lie between the LQR gains of the
  /// control weights r' = high and r' = low (absolute weights), step by step, as the authors'
  /// code for Figs. 4-5 derived them (docs/paper-differences.md); worst case takes the first (the
  /// smaller gain), randomized a uniform point between the two (vectors for Scheme 5, one draw per
  /// step).
  std::optional<FactorRange> control_weight_range;
  double reference = 10;                      ///< R_t (SchemeTraits::uses_reference)
  FactorRange reference_range{1.0 / 3, 3.0};  ///< R_t in [low R_t, high R_t] (uses_reference_range)
  MseUpdate mse_update = MseUpdate::sdr;      ///< Scheme 3 (SchemeTraits::uses_mse_update)
  DecoderPrior decoder_prior = DecoderPrior::prediction;  ///< SchemeTraits::uses_decoder_prior
  PxRecursion px_recursion = PxRecursion::compound;       ///< SchemeTraits::uses_scaling
  Shortcuts shortcuts;  ///< the authors' shortcuts, all off by default
  int runs = 1024;      ///< R in [2, 2^24]
  int horizon = 100;    ///< T in [1, 100000]
  std::uint64_t seed = 1;
  /// Stop once the standard error of Jbar_T is at most this (finite, > 0), runs being the cap.
  /// Checked after every target_check_runs runs (and at the cap), in run order, so the runs
  /// used do not depend on the threads; stopped after R runs, the result is exactly that of a
  /// job of R runs. The whole job only (not with a shard).
  std::optional<double> target_stderr;
  /// The share of the runs to simulate: blocks b of summary_block_runs runs with b mod N = K - 1
  /// (simulate_share; simulate_closed_loop runs the whole job).
  Shard shard;
  /// Called on the calling thread after each batch of runs with (runs done, runs of the share).
  std::function<void(long, long)> progress;
  /// Called on the calling thread after each batch of runs (e.g. to save it).
  std::function<void(const SimulationCheckpoint&)> checkpoint;
  /// Continue from a checkpoint of the same job (invalid_parameter if it does not fit).
  std::optional<SimulationCheckpoint> resume;
};

/// What a scheme's sensor and controller do, and so which options a run reads: the one answer
/// to these questions, for the simulator and for every face that builds its options. Besides
/// scheme, runs, horizon, seed and the callbacks, each scheme reads:
/// - two_sided (Scheme 1): nothing else; the two-sided code, sending the innovation.
/// - linear (Scheme 2): nothing else; the linear code, sending the innovation.
/// - modulo (Scheme 3): encoder and mse_update; the modulo code, sending the innovation.
/// - uncertain (Scheme 4): code (modulo or linear; two_sided is refused), scaling, gain_range,
///   decoder_prior, and with the modulo code encoder; the sensor sends the state.
/// - tracking (Scheme 5): code and reference; with the two-sided code (the benchmark, sending
///   the innovation) nothing else; with the modulo or linear code (sending the state) also
///   scaling, gain_range, reference_range, decoder_prior, and with the modulo code encoder.
struct SchemeTraits {
  /// The code the sensor runs: Scheme 1 two_sided, Scheme 2 linear, Scheme 3 modulo, Schemes
  /// 4-5 the options' code.
  SensorCode code = SensorCode::modulo;
  /// The sensor knows the controller's prediction Xhat_{t|t-1} and sends the prediction error
  /// at the power P_{t|t-1} (Schemes 1-3, and Scheme 5's two-sided benchmark, which also sees
  /// the SI). Otherwise (Schemes 4-5 with the linear or modulo code) it sends the state X_t at
  /// the power P_{X_t} of its own power recursion.
  bool sends_innovation = true;
  /// Reads SimulationOptions::code: Schemes 4-5 (Schemes 1-3 fix their code).
  bool uses_code = false;
  /// code == modulo: reads SimulationOptions::encoder, which must then be given.
  bool uses_modulo_code = false;
  /// The sensor's power recursion (!sends_innovation): reads SimulationOptions::scaling and
  /// SimulationOptions::gain_range.
  bool uses_scaling = false;
  /// Scheme 5: reads SimulationOptions::reference, the R_t the plant tracks.
  bool uses_reference = false;
  /// Scheme 5's power recursion (uses_reference and uses_scaling): reads
  /// SimulationOptions::reference_range.
  bool uses_reference_range = false;
  /// Scheme 3: reads SimulationOptions::mse_update.
  bool uses_mse_update = false;
  /// A decoder with a prior of the state (!sends_innovation): reads
  /// SimulationOptions::decoder_prior.
  bool uses_decoder_prior = false;
  /// The controller's P_{t|t} is its decoder's exact posterior variance (the modulo code sending
  /// the state, Schemes 4-5), not the shared recursion's P_{t|t-1}/SDR.
  bool filters_with_posterior_variance = false;
};

/// The traits of `scheme` with sensor code `code` (which only Schemes 4-5 read). Throws
/// conflicting_parameters naming "encoder" and "scheme" for the two-sided code with Scheme 4.
SchemeTraits scheme_traits(Scheme scheme, SensorCode code);
/// The traits of the options' scheme and code.
SchemeTraits scheme_traits(const SimulationOptions& options);

/// Jbar_t for t = 1..T over the runs: the running average of the stage costs q X_t^2 + r U_t^2
/// (Scheme 5: Shortcuts::tracking_cost, by default the state part q X_t^2 + q eta_t^2 that the
/// paper's Fig. 5 plots), the terminal cost (the same stage cost at T + 1 without U) added at
/// t = T.
struct SimulationResult {
  std::vector<double> cost_mean;       ///< mean of Jbar_t over the runs
  std::vector<double> cost_stderr;     ///< its standard error (sample deviation / sqrt(R))
  std::vector<double> predicted_cost;  ///< the deterministic Jbar_t; empty where there is none
  double channel_power = 0;            ///< mean E[A_t^2] over runs and steps
  double channel_power_stderr = 0;     ///< its standard error over the runs
  std::string prediction;              ///< what predicted_cost is, or why there is none
  long runs = 0;                       ///< the runs averaged (fewer than asked: target met)
  /// With SimulationOptions::target_stderr: whether cost_stderr.back() reached it.
  bool target_met = false;
};

/// The sensor's range of the gain at step `t` (1-based) as `options` set it: the gains at the
/// two ends (row vectors on (X, eta); eta's component 0 for Scheme 4), worst case first.
struct GainRange {
  Eigen::RowVector2d worst, other;
};
/// Throws invalid_parameter for t outside [1, horizon] or a range as simulate_closed_loop does.
GainRange sensor_gain_range(const ControlSetup& setup, const SiModel& si,
                            const SimulationOptions& options, int t);

/// Runs the simulation in parallel over runs (OpenMP). Throws invalid_parameter for an option
/// out of its range (runs, horizon, a range not 0 < low <= high, a reference not finite, a
/// resume that does not fit), missing_parameter naming alpha, beta and delta for the modulo code
/// without an encoder, and conflicting_parameters as scheme_traits() does.
SimulationResult simulate_closed_loop(const ControlSetup& setup, const SiModel& si,
                                      const SimulationOptions& options);

/// The share options.shard of the job's runs: the summary of each of its blocks, in block order,
/// for merge_shares. Throws as simulate_closed_loop does, and invalid_parameter naming "shard"
/// when the share holds no runs (N above the job's block_count(runs)).
std::vector<RunSummary> simulate_share(const ControlSetup& setup, const SiModel& si,
                                       const SimulationOptions& options);

/// The complete checkpoint of a job of `runs` runs from the summaries of all its blocks, in
/// block order: resumed from, simulate_closed_loop runs nothing and gives exactly the result one
/// process gives. Throws invalid_parameter for a block of the wrong size or horizon.
SimulationCheckpoint merge_shares(long runs, int horizon, const std::vector<RunSummary>& blocks);

}  // namespace modjscc::simulate
