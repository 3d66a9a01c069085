#include "modjscc/simulate/closed_loop.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <stdexcept>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/riccati.hpp"
#include "modjscc/core/setting.hpp"
#include "modjscc/quadrature/sdr.hpp"
#include "modjscc/simulate/expected_cost.hpp"
#include "modjscc/simulate/linear_codec.hpp"
#include "modjscc/simulate/modulo_codec.hpp"
#include "modjscc/simulate/random_streams.hpp"
#include "modjscc/simulate/two_sided_codec.hpp"

namespace modjscc::simulate {
namespace {

constexpr int max_runs = 1 << 24;
constexpr int max_horizon = 100000;
// Runs are simulated in blocks of at most 4096 runs whose Jbar_t rows fit in about 128 MB.
constexpr long block_values = 1L << 24;
constexpr long max_block_runs = 4096;
const double one_db = std::pow(10.0, 0.1);

void validate(const SimulationOptions& options) {
  if (options.runs < 2 || options.runs > max_runs)
    throw invalid_parameter("runs", options.runs, "[2, 16777216]");
  if (options.horizon < 1 || options.horizon > max_horizon)
    throw invalid_parameter("horizon", options.horizon, "[1, 100000]");
  const bool needs_encoder =
      options.scheme == Scheme::modulo ||
      ((options.scheme == Scheme::uncertain || options.scheme == Scheme::tracking) &&
       options.code == SensorCode::modulo);
  if (needs_encoder && !options.encoder)
    throw std::invalid_argument("the modulo code needs coefficients (alpha, beta, delta)");
  if (options.scheme == Scheme::uncertain && options.code == SensorCode::two_sided)
    throw std::invalid_argument(
        "code = two-sided is Scheme 1 (scheme two-sided); Scheme 4 takes modulo or linear");
  validate("gain_range", options.gain_range);
  validate("reference_range", options.reference_range);
  require_finite("reference", options.reference);
}

bool sends_innovation(Scheme scheme) {
  return scheme == Scheme::linear || scheme == Scheme::modulo;
}

// The code the sensor actually runs, whatever the scheme.
SensorCode effective_code(const SimulationOptions& options) {
  switch (options.scheme) {
    case Scheme::two_sided:
      return SensorCode::two_sided;
    case Scheme::linear:
      return SensorCode::linear;
    case Scheme::modulo:
      return SensorCode::modulo;
    default:
      return options.code;
  }
}

// The LQR gains L_t (t = 1..T) of the horizon-T problem as row vectors on (X, eta); for the
// regulation schemes the eta component is zero.
std::vector<Eigen::RowVector2d> control_gains(const ControlSetup& setup, Scheme scheme,
                                              int horizon) {
  std::vector<Eigen::RowVector2d> gains(static_cast<std::size_t>(horizon));
  if (scheme == Scheme::tracking) {
    const Eigen::Matrix2d A = integral_action_dynamics(setup.lambda());
    const Eigen::Vector2d B = integral_action_input();
    const Eigen::Matrix2d Q = setup.q() * Eigen::Matrix2d::Identity();
    Eigen::Matrix2d next = Q;  // S_{T+1}
    for (int t = horizon; t >= 1; --t) {
      const VectorRiccatiSolution step = riccati_step(A, B, Q, setup.r(), next);
      gains[t - 1] = step.L;
      next = step.S;
    }
    return gains;
  }
  const RiccatiSchedule schedule =
      finite_horizon_riccati(setup.lambda(), std::vector<double>(horizon + 1, setup.q()),
                             std::vector<double>(horizon, setup.r()));
  for (int t = 0; t < horizon; ++t) gains[t] = Eigen::RowVector2d(schedule.L[t], 0.0);
  return gains;
}

// The sensor's model of the second moments of z_t = (X_t, eta_t) in Schemes 4-5 (paper eqs.
// (Recursive state power) and (Covariance Recursive)), driven by the gain and reference it
// assumes: z_{t+1} = F z_t + B L' ztilde_{t|t} + (W_t, 0) + (0, R'), F = A - B L', with the
// estimation error ztilde uncorrelated with the estimate and of covariance diag(P_{t|t},
// P^eta_{t|t}). For Scheme 4 (no reference, L'_eta = 0) the X row is the paper's scalar
// recursion P_X' = sigma_W^2 + (lambda - L')^2 P_X + L'(2 lambda - L') P_{t|t}.
class SensorPowerModel {
 public:
  explicit SensorPowerModel(double sigma_w2) : noise_(sigma_w2) {
    moment_ << sigma_w2, 0, 0, 0;  // z_1 = (W_0, 0)
  }
  double state_power() const { return moment_(0, 0); }

  void advance(const Eigen::Matrix2d& A, const Eigen::RowVector2d& assumed_gain,
               double assumed_reference, double filtered, double eta_filtered) {
    const Eigen::Vector2d B = integral_action_input();
    const Eigen::Matrix2d F = A - B * assumed_gain;
    const Eigen::Matrix2d error = Eigen::Vector2d(filtered, eta_filtered).asDiagonal();
    const Eigen::Matrix2d feedback = B * assumed_gain;  // B L'
    const Eigen::Vector2d reference(0.0, assumed_reference);
    Eigen::Matrix2d next = F * moment_ * F.transpose() + feedback * error * feedback.transpose() +
                           F * error * feedback.transpose() + feedback * error * F.transpose() +
                           F * mean_ * reference.transpose() +
                           reference * mean_.transpose() * F.transpose() +
                           reference * reference.transpose();
    next(0, 0) += noise_;
    moment_ = 0.5 * (next + next.transpose());
    mean_ = F * mean_ + reference;
  }

 private:
  double noise_;
  Eigen::Vector2d mean_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d moment_;
};

// Everything a run needs that does not depend on its random draws.
class LoopModel {
 public:
  LoopModel(const ControlSetup& setup, const SiModel& si, const SimulationOptions& options)
      : setup_(setup),
        si_(si),
        options_(options),
        code_(effective_code(options)),
        gains_(control_gains(setup, options.scheme, options.horizon)),
        A_(integral_action_dynamics(setup.lambda())),
        two_sided_(setup.snr()),
        linear_(setup.snr()) {
    if (options.encoder) {
      modulo_sensor_.emplace(*options.encoder);
      modulo_controller_.emplace(*options.encoder, setup.snr());
    }
  }

  const ControlSetup& setup() const { return setup_; }
  const SimulationOptions& options() const { return options_; }
  SensorCode code() const { return code_; }
  const Eigen::RowVector2d& gain(int t) const { return gains_[t]; }
  double noise_power(double predicted) const { return si_.noise_power(predicted); }
  const Eigen::Matrix2d& dynamics() const { return A_; }

  // The modulo code's SDR at a step's SI ratio, memoized (with a fixed ratio, or once P has
  // settled, the ratio repeats exactly). Not thread-safe: filled by the nominal pass, before the
  // runs, which then only read it.
  double modulo_sdr(double predicted) {
    const double s2 = si_.si_noise_ratio(predicted);
    const auto known = sdr_cache_.find(s2);
    if (known != sdr_cache_.end()) return known->second;
    double sdr;
    if (options_.scheme == Scheme::modulo && options_.mse_update == MseUpdate::linear_minus_1db) {
      sdr = (1 + setup_.snr() + 1 / s2) * one_db;
    } else {
      quadrature::SdrOptions accurate;
      accurate.relative_tolerance = 1e-10;
      sdr = quadrature::sdr_modulo(*options_.encoder, Setting(1.0, s2, setup_.snr()), accurate).sdr;
    }
    return sdr_cache_[s2] = sdr;
  }
  double cached_modulo_sdr(double predicted) const {
    const auto known = sdr_cache_.find(si_.si_noise_ratio(predicted));
    if (known == sdr_cache_.end())
      throw std::logic_error("closed loop: modulo SDR not computed by the nominal pass");
    return known->second;
  }

  // P_{t|t} from P_{t|t-1}, the SI noise and the sensor's normalization.
  template <class SdrLookup>
  double filtered_variance(double predicted, double pz, double state_power,
                           SdrLookup&& modulo_sdr_at) const {
    switch (code_) {
      case SensorCode::two_sided:
        return two_sided_.filtered_variance(predicted, pz);
      case SensorCode::linear:
        return linear_.filtered_variance(
            predicted, pz, sends_innovation(options_.scheme) ? predicted : state_power);
      case SensorCode::modulo:
        return predicted / modulo_sdr_at(predicted);
    }
    return 0;
  }

  // Schemes 4-5 with the modulo code: the controller's P_{t|t} is the exact posterior variance
  // of its decoder. The paper's P_{t|t-1}/SDR would ignore that the sensor normalizes by
  // P_{X_t} >= P_{t|t-1}, and an overconfident prior makes the loop diverge where P_{X_t} >> P
  // (Fig. 5, with its reference). The shared recursion behind P_{X_t} keeps the paper's form.
  bool filters_with_posterior_variance() const {
    return code_ == SensorCode::modulo && !sends_innovation(options_.scheme);
  }

  // The controller's estimate Xhat_{t|t} from (x, y, noise) at prediction (mean, P), and for
  // the modulo code its posterior variance. `channel_input` receives A_t.
  struct Estimate {
    double mean = 0, variance = 0;
  };
  Estimate estimate(double x, double y, double channel_noise, double prediction, double predicted,
                    double pz, double state_power, double& channel_input) const {
    if (code_ == SensorCode::two_sided) {
      channel_input = TwoSidedSensor().encode(x, y, prediction, predicted, pz);
      return {two_sided_.decode(channel_input + channel_noise, y, prediction, predicted, pz)};
    }
    // Schemes 2-3 send the prediction error at P_{t|t-1}; Schemes 4-5 the state at P_{X_t}.
    const bool innovation = sends_innovation(options_.scheme);
    const double source = innovation ? x - prediction : x;
    const double p_enc = innovation ? predicted : state_power;
    double prior_mean = innovation ? 0.0 : prediction, prior_variance = predicted;
    const double side_information = innovation ? y - prediction : y;
    if (!innovation && options_.decoder_prior == DecoderPrior::state_power) {
      prior_mean = 0.0;
      prior_variance = state_power;
    }
    if (code_ == SensorCode::linear) {
      channel_input = LinearSensor().encode(source, p_enc);
      const double decoded = linear_.decode(channel_input + channel_noise, side_information,
                                            prior_mean, prior_variance, pz, p_enc);
      return {innovation ? prediction + decoded : decoded};
    }
    channel_input = modulo_sensor_->encode(source, p_enc);
    const quadrature::PosteriorMoments posterior = modulo_controller_->moments(
        channel_input + channel_noise, side_information, prior_mean, prior_variance, pz, p_enc);
    return {innovation ? prediction + posterior.mean : posterior.mean, posterior.variance};
  }

 private:
  const ControlSetup& setup_;
  const SiModel& si_;
  const SimulationOptions& options_;
  SensorCode code_;
  std::vector<Eigen::RowVector2d> gains_;
  Eigen::Matrix2d A_;
  TwoSidedController two_sided_;
  LinearController linear_;
  std::optional<ModuloSensor> modulo_sensor_;
  std::optional<ModuloController> modulo_controller_;
  std::map<double, double> sdr_cache_;
};

// The controller's error variances and the sensor's power model, advanced one step: the part of
// a run that its random draws touch only through the randomized scaling.
struct Variances {
  double predicted;         // P_{t|t-1}
  double eta_filtered = 0;  // P^eta_{t|t}: eta_1 is known
  SensorPowerModel power;
};

// The gain and reference the sensor assumes at step t (Schemes 4-5).
struct Assumption {
  Eigen::RowVector2d gain;
  double reference;
};
Assumption worst_case(const LoopModel& model, int t) {
  const SimulationOptions& o = model.options();
  return {o.gain_range.low * model.gain(t),
          o.scheme == Scheme::tracking ? o.reference_range.high * o.reference : 0.0};
}

// One step of the variance recursions given P_{t|t}.
void advance(const LoopModel& model, Variances& v, double filtered, const Assumption& assumed) {
  v.power.advance(model.dynamics(), assumed.gain, assumed.reference, filtered, v.eta_filtered);
  v.eta_filtered += filtered;
  const double lambda = model.setup().lambda();
  v.predicted = lambda * lambda * filtered + model.setup().sigma_w2();
}

// The recursions without noise, at the worst-case scaling: P_{t|t-1}, P_{t|t} for t = 1..T.
// Fills the model's SDR cache for every step the runs will meet.
struct Schedule {
  std::vector<double> predicted, filtered;
};
Schedule nominal_schedule(LoopModel& model) {
  const int horizon = model.options().horizon;
  Schedule schedule{std::vector<double>(horizon), std::vector<double>(horizon)};
  Variances v{model.setup().sigma_w2(), 0, SensorPowerModel(model.setup().sigma_w2())};
  for (int t = 0; t < horizon; ++t) {
    const double pz = model.noise_power(v.predicted);
    const double filtered = model.filtered_variance(v.predicted, pz, v.power.state_power(),
                                                    [&](double P) { return model.modulo_sdr(P); });
    schedule.predicted[t] = v.predicted;
    schedule.filtered[t] = filtered;
    advance(model, v, filtered, worst_case(model, t));
  }
  return schedule;
}

// One run: fills `costs` with its Jbar_t (t = 1..T); returns its mean channel power.
double simulate_run(const LoopModel& model, std::uint64_t run, double* costs) {
  const SimulationOptions& o = model.options();
  const ControlSetup& setup = model.setup();
  RandomStream plant(o.seed, run, Stream::plant_noise), side(o.seed, run, Stream::side_information),
      channel(o.seed, run, Stream::channel), scaling(o.seed, run, Stream::scaling);
  const bool tracking = o.scheme == Scheme::tracking;
  const double lambda = setup.lambda(), sigma_w = std::sqrt(setup.sigma_w2());
  const double noise_sd = 1 / std::sqrt(setup.snr());
  const double reference = tracking ? o.reference : 0.0;

  double x = sigma_w * plant.normal(), eta = 0;  // X_1 = W_0, eta_1 = 0
  double prediction = 0, eta_estimate = 0;       // Xhat_{1|0}, etahat_1
  // What sensor and controller both compute (behind P_{X_t}), and the controller's own
  // P_{t|t-1}; the two differ only where the controller filters with its posterior variance.
  Variances v{setup.sigma_w2(), 0, SensorPowerModel(setup.sigma_w2())};
  double predicted = setup.sigma_w2();
  double total = 0, power = 0;
  auto stage = [&](double state, double control) {
    const double error = state - reference;
    return tracking ? setup.q() * error * error
                    : setup.q() * state * state + setup.r() * control * control;
  };
  for (int t = 0; t < o.horizon; ++t) {
    const double pz = model.noise_power(predicted);
    const double y = x + std::sqrt(pz) * side.normal();
    double channel_input = 0;
    const double channel_noise = noise_sd * channel.normal();
    LoopModel::Estimate decoded;
    try {
      decoded = model.estimate(x, y, channel_noise, prediction, predicted, pz,
                               v.power.state_power(), channel_input);
    } catch (const outside_supported_range& error) {
      // A controller that has lost track (its error many prediction deviations wide) meets
      // observations its prior calls impossible; say where, not only what.
      throw outside_supported_range(
          "run " + std::to_string(run) + " lost track at t = " + std::to_string(t + 1) +
          ": X_t - Xhat_{t|t-1} = " + format_number(x - prediction) +
          " against sqrt(P_{t|t-1}) = " + format_number(std::sqrt(predicted)) +
          ", the closed loop diverges at this setting (" + error.what() + ")");
    }
    const double estimate = decoded.mean;
    power += channel_input * channel_input;
    const double shared_filtered =
        model.filtered_variance(v.predicted, model.noise_power(v.predicted), v.power.state_power(),
                                [&](double P) { return model.cached_modulo_sdr(P); });
    const double filtered =
        model.filters_with_posterior_variance() ? decoded.variance : shared_filtered;
    const double control = -model.gain(t).dot(Eigen::Vector2d(estimate, eta_estimate));
    total += stage(x, control);
    costs[t] = total / (t + 1);
    // Plant, controller and the sensor's power model move to t + 1.
    const double next_x = lambda * x + sigma_w * plant.normal() + control;
    eta += reference - x;
    x = next_x;
    eta_estimate += reference - estimate;
    prediction = lambda * estimate + control;
    Assumption assumed = worst_case(model, t);
    if (o.scaling == Scaling::randomized && !sends_innovation(o.scheme) &&
        o.scheme != Scheme::two_sided) {
      assumed.gain = scaling.uniform(o.gain_range.low, o.gain_range.high) * model.gain(t);
      if (tracking)
        assumed.reference =
            scaling.uniform(o.reference_range.low, o.reference_range.high) * o.reference;
    }
    advance(model, v, shared_filtered, assumed);
    predicted = lambda * lambda * filtered + setup.sigma_w2();
  }
  costs[o.horizon - 1] += stage(x, 0.0) / o.horizon;
  return power / o.horizon;
}

// Where the Kalman recursion gives the expected cost, and what that prediction is.
std::string prediction_kind(const SimulationOptions& o, SensorCode code) {
  switch (o.scheme) {
    case Scheme::two_sided:
    case Scheme::linear:
      return "exact expected cost (jointly Gaussian, linear scheme)";
    case Scheme::modulo:
      return o.mse_update == MseUpdate::sdr
                 ? "Theorem 1's Gaussian approximation: P_{t|t} = P_{t|t-1}/SDR"
                 : "the authors' recursion: the linear scheme's P_{t|t} lowered by 1 dB";
    case Scheme::uncertain:
      if (code == SensorCode::linear && o.scaling == Scaling::worst_case &&
          o.decoder_prior == DecoderPrior::prediction)
        return "exact expected cost (linear code, worst-case scaling)";
      return "";
    case Scheme::tracking:
      return "";
  }
  return "";
}

}  // namespace

std::string to_string(Scheme scheme) {
  switch (scheme) {
    case Scheme::two_sided:
      return "two-sided";
    case Scheme::linear:
      return "linear";
    case Scheme::modulo:
      return "modulo";
    case Scheme::uncertain:
      return "uncertain";
    case Scheme::tracking:
      return "tracking";
  }
  return "";
}

Scheme parse_scheme(const std::string& text) {
  for (Scheme scheme :
       {Scheme::two_sided, Scheme::linear, Scheme::modulo, Scheme::uncertain, Scheme::tracking})
    if (text == to_string(scheme)) return scheme;
  throw std::invalid_argument("scheme = '" + text +
                              "' is not one of the valid values {two-sided, linear, modulo, "
                              "uncertain, tracking}");
}

SimulationResult simulate_closed_loop(const ControlSetup& setup, const SiModel& si,
                                      const SimulationOptions& options) {
  validate(options);
  LoopModel model(setup, si, options);
  const Schedule schedule = nominal_schedule(model);
  const int horizon = options.horizon, runs = options.runs;

  SimulationResult result;
  result.prediction = prediction_kind(options, model.code());
  if (!result.prediction.empty()) {
    std::vector<double> gains(horizon);
    for (int t = 0; t < horizon; ++t) gains[t] = model.gain(t)(0);
    result.predicted_cost =
        expected_running_cost(setup, gains, schedule.predicted, schedule.filtered);
  } else {
    result.prediction = options.scheme == Scheme::tracking
                            ? "none: Scheme 5 has no closed-form cost"
                            : "none: the decoder is not the exact Kalman filter here";
  }

  // Welford's running mean and sum of squared deviations over runs, in run order.
  SimulationCheckpoint state;
  state.mean.assign(horizon, 0.0);
  state.squares.assign(horizon, 0.0);
  if (options.resume) {
    const SimulationCheckpoint& resume = *options.resume;
    if (resume.runs_done < 0 || resume.runs_done > runs)
      throw invalid_parameter("resume.runs_done", static_cast<double>(resume.runs_done),
                              "[0, runs]");
    if (resume.mean.size() != state.mean.size() || resume.squares.size() != state.mean.size())
      throw invalid_parameter("resume.mean.size", static_cast<double>(resume.mean.size()),
                              "{horizon}");
    state = resume;
  }
  std::vector<double>& mean = state.mean;
  std::vector<double>& squares = state.squares;
  const long block =
      std::clamp<long>(block_values / horizon, 1, std::min<long>(runs, max_block_runs));
  std::vector<double> rows(static_cast<std::size_t>(block * horizon));
  std::vector<double> powers(static_cast<std::size_t>(block));
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(block));
  for (long first = state.runs_done; first < runs; first += block) {
    const long count = std::min<long>(block, runs - first);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < count; ++i) {
      try {
        powers[i] = simulate_run(model, static_cast<std::uint64_t>(first + i), &rows[i * horizon]);
        errors[i] = nullptr;
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
    for (long i = 0; i < count; ++i) {
      if (errors[i]) std::rethrow_exception(errors[i]);
      const double n = static_cast<double>(first + i + 1);
      const double* row = &rows[i * horizon];
      for (int t = 0; t < horizon; ++t) {
        const double delta = row[t] - mean[t];
        mean[t] += delta / n;
        squares[t] += delta * (row[t] - mean[t]);
      }
      state.power_total += powers[i];
    }
    state.runs_done = first + count;
    if (options.checkpoint) options.checkpoint(state);
    if (options.progress) options.progress(first + count, runs);
  }
  result.cost_mean = mean;
  result.cost_stderr.resize(horizon);
  for (int t = 0; t < horizon; ++t)
    result.cost_stderr[t] = std::sqrt(squares[t] / (runs - 1.0) / runs);
  result.channel_power = state.power_total / runs;
  return result;
}

}  // namespace modjscc::simulate
