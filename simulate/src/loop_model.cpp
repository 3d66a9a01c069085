#include "loop_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "modjscc/core/riccati.hpp"

namespace modjscc::simulate {
namespace {

// The LQR gains L_t (t = 1..T) of the horizon-T problem as row vectors on (X, eta); for the
// regulation schemes the eta component is zero.
std::vector<Eigen::RowVector2d> control_gains(const ControlSetup& setup, bool tracking, int horizon,
                                              double r) {
  std::vector<Eigen::RowVector2d> gains(static_cast<std::size_t>(horizon));
  if (tracking) {
    const Eigen::Matrix2d A = integral_action_dynamics(setup.lambda());
    const Eigen::Vector2d B = integral_action_input();
    const Eigen::Matrix2d Q = setup.q() * Eigen::Matrix2d::Identity();
    Eigen::Matrix2d next = Q;  // S_{T+1}
    for (int t = horizon; t >= 1; --t) {
      const VectorRiccatiSolution step = riccati_step(A, B, Q, r, next);
      gains[t - 1] = step.L;
      next = step.S;
    }
    return gains;
  }
  const RiccatiSchedule schedule = finite_horizon_riccati(
      setup.lambda(), std::vector<double>(horizon + 1, setup.q()), std::vector<double>(horizon, r));
  for (int t = 0; t < horizon; ++t) gains[t] = Eigen::RowVector2d(schedule.L[t], 0.0);
  return gains;
}

// What the linear and modulo codes send, at which power, and the decoder's SI and prior.
struct CodedSource {
  double source, p_enc, side_information, prior_mean, prior_variance;
};

}  // namespace

SensorPowerModel::SensorPowerModel(double sigma_w2, PxRecursion recursion, double eta_1)
    : noise_(sigma_w2), recursion_(recursion), reported_(sigma_w2) {
  assumed_.mean << 0, eta_1;
  assumed_.second << sigma_w2, 0, 0, eta_1 * eta_1;  // z_1 = (W_0, eta_1)
  true_ = assumed_;
}

SensorPowerModel::Moments SensorPowerModel::step(const Moments& from, const Eigen::Matrix2d& A,
                                                 const Eigen::RowVector2d& gain, double reference,
                                                 double filtered, double eta_filtered) const {
  const Eigen::Vector2d B = integral_action_input();
  const Eigen::Matrix2d F = A - B * gain;
  const Eigen::Matrix2d error = Eigen::Vector2d(filtered, eta_filtered).asDiagonal();
  const Eigen::Matrix2d feedback = B * gain;  // B L'
  const Eigen::Vector2d shift(0.0, reference);
  Eigen::Matrix2d next = F * from.second * F.transpose() + feedback * error * feedback.transpose() +
                         F * error * feedback.transpose() + feedback * error * F.transpose() +
                         F * from.mean * shift.transpose() +
                         shift * from.mean.transpose() * F.transpose() + shift * shift.transpose();
  next(0, 0) += noise_;
  return {F * from.mean + shift, 0.5 * (next + next.transpose())};
}

void SensorPowerModel::advance(const Eigen::Matrix2d& A, const Eigen::RowVector2d& assumed_gain,
                               double assumed_reference, const Eigen::RowVector2d& true_gain,
                               double true_reference, double filtered, double eta_filtered) {
  switch (recursion_) {
    case PxRecursion::compound:
      assumed_ = step(assumed_, A, assumed_gain, assumed_reference, filtered, eta_filtered);
      reported_ = assumed_.second(0, 0);
      return;
    case PxRecursion::current_step:
      reported_ =
          step(true_, A, assumed_gain, assumed_reference, filtered, eta_filtered).second(0, 0);
      break;
    case PxRecursion::oracle:
      break;
  }
  true_ = step(true_, A, true_gain, true_reference, filtered, eta_filtered);
  if (recursion_ == PxRecursion::oracle) reported_ = true_.second(0, 0);
}

LoopModel::LoopModel(const ControlSetup& setup, const SiModel& si, const SimulationOptions& options)
    : setup_(setup),
      si_(si),
      options_(options),
      traits_(scheme_traits(options)),
      randomized_scaling_(traits_.uses_scaling && options.scaling == Scaling::randomized),
      closed_form_(
          !traits_.uses_modulo_code ||
          (!traits_.sends_innovation && options.shortcuts.modulo_mse != ModuloMse::posterior)),
      filters_with_posterior_(traits_.filters_with_posterior_variance &&
                              options.shortcuts.modulo_mse == ModuloMse::posterior),
      gains_(control_gains(setup, traits_.uses_reference, options.horizon, setup.r())),
      A_(integral_action_dynamics(setup.lambda())),
      two_sided_(setup.snr()),
      linear_(setup.snr()) {
  if (traits_.uses_scaling && options.control_weight_range) {
    const FactorRange& weights = *options.control_weight_range;
    worst_gains_ = control_gains(setup, traits_.uses_reference, options.horizon, weights.high);
    other_gains_ = control_gains(setup, traits_.uses_reference, options.horizon, weights.low);
  }
  if (traits_.uses_modulo_code) {
    modulo_sensor_.emplace(*options.encoder);
    modulo_controller_.emplace(*options.encoder, setup.snr());
  }
}

double LoopModel::noise_power(double predicted, double sensor_power) const {
  const Shortcuts& s = shortcuts();
  if (s.decoder_si == DecoderSi::none) return std::numeric_limits<double>::infinity();
  const bool at_state_power = !traits_.sends_innovation && s.si_noise == SiNoise::state_power;
  return si_.noise_power(at_state_power ? sensor_power : predicted);
}

double LoopModel::closed_form_filtered_variance(const SharedVariances& v) const {
  const double p_x = sensor_power(v), pz = noise_power(v.predicted, p_x);
  const double lowered_half_db = std::pow(10.0, -1.0 / 20);  // the authors' factor: 0.5 dB
  const bool without_si = std::isinf(pz);  // the two-sided code then sends like the linear one
  if (traits_.code == SensorCode::two_sided && !without_si)
    return two_sided_.filtered_variance(v.predicted, pz);
  if (traits_.code == SensorCode::modulo) {
    if (shortcuts().modulo_mse == ModuloMse::constant) {
      // The normalized linear distortion at the SI of the prediction, lowered by 0.5 dB.
      const double s2 = si_.si_noise_ratio(v.predicted), one_minus_rho2 = s2 / (1 + s2);
      return lowered_half_db * one_minus_rho2 / (1 + one_minus_rho2 * setup_.snr()) *
             setup_.sigma_w2();
    }
    // ModuloMse::linear_minus_1db: P_{t|t-1} over the linear companion's 1 + SNR P'/P'_X.
    const LinearCompanion& c = *v.companion;
    return lowered_half_db * v.predicted * companion_filtered_variance(c) / c.predicted;
  }
  const double p_enc = traits_.sends_innovation ? v.predicted : p_x;
  const double linear = without_si ? linear_.filtered_variance_without_si(v.predicted, p_enc)
                                   : linear_.filtered_variance(v.predicted, pz, p_enc);
  return traits_.sends_innovation ? linear : shortcuts().linear_mse_factor * linear;
}

GainRange LoopModel::gain_range(int t) const {
  if (!worst_gains_.empty()) return {worst_gains_[t], other_gains_[t]};
  return {options_.gain_range.low * gain(t), options_.gain_range.high * gain(t)};
}

Assumption LoopModel::worst_case(int t) const {
  const bool known = shortcuts().reference_at_sensor == ReferenceAtSensor::known;
  return {gain_range(t).worst,
          traits_.uses_reference && !known ? options_.reference_range.high * options_.reference
                                           : reference(),
          gain(t), reference()};
}

Assumption LoopModel::assumption(int t, RandomStream& scaling) const {
  Assumption assumed = worst_case(t);
  if (randomized_scaling_) {
    const FactorRange& gains = options_.gain_range;
    if (worst_gains_.empty()) {
      assumed.gain = scaling.uniform(gains.low, gains.high) * gain(t);
    } else {  // each component uniform between the two gains' (as the authors drew them)
      const GainRange range = gain_range(t);
      for (int k = 0; k < 2; ++k) {
        const auto [low, high] = std::minmax(range.worst(k), range.other(k));
        assumed.gain(k) = scaling.uniform(low, high);
      }
    }
    if (traits_.uses_reference_range &&
        shortcuts().reference_at_sensor == ReferenceAtSensor::range) {
      const FactorRange& references = options_.reference_range;
      assumed.reference = scaling.uniform(references.low, references.high) * options_.reference;
    }
  }
  return assumed;
}

double LoopModel::companion_filtered_variance(const LinearCompanion& c) const {
  return linear_.filtered_variance_without_si(
      c.predicted, LinearCompanion::power_factor * c.power.state_power());
}

void LoopModel::advance_loop(LoopVariances& v, double filtered, const Assumption& assumed) const {
  v.power.advance(A_, assumed.gain, assumed.reference, assumed.true_gain, assumed.true_reference,
                  filtered, v.eta_filtered);
  v.eta_filtered += filtered;
  const double lambda = setup_.lambda();
  v.predicted = lambda * lambda * filtered + setup_.sigma_w2();
}

void LoopModel::advance(SharedVariances& v, double filtered, const Assumption& assumed) const {
  if (v.companion) advance_loop(*v.companion, companion_filtered_variance(*v.companion), assumed);
  advance_loop(v, filtered, assumed);
}

StepEstimate LoopModel::two_sided_estimate(double x, double y, double channel_noise,
                                           double prediction, double predicted, double pz) const {
  StepEstimate out;
  out.channel_input = TwoSidedSensor().encode(x, y, prediction, predicted, pz);
  out.mean = two_sided_.decode(out.channel_input + channel_noise, y, prediction, predicted, pz);
  return out;
}

StepEstimate LoopModel::estimate(double x, double y, double channel_noise, double prediction,
                                 double predicted, double pz, double state_power) const {
  const bool without_si = std::isinf(pz);  // DecoderSi::none (linear and two-sided codes)
  if (traits_.code == SensorCode::two_sided && !without_si)
    return two_sided_estimate(x, y, channel_noise, prediction, predicted, pz);
  // Schemes 2-3 send the prediction error at P_{t|t-1}; Schemes 4-5 the state at P_{X_t}, and
  // decode it with the prediction as prior, or the authors' N(0, P_{X_t}).
  const CodedSource c = traits_.sends_innovation
                            ? CodedSource{x - prediction, predicted, y - prediction, 0.0, predicted}
                        : options_.decoder_prior == DecoderPrior::state_power
                            ? CodedSource{x, state_power, y, 0.0, state_power}
                            : CodedSource{x, state_power, y, prediction, predicted};
  StepEstimate out;
  if (traits_.code != SensorCode::modulo) {  // linear, or two-sided without SI
    out.channel_input = LinearSensor().encode(c.source, c.p_enc);
    const double b = out.channel_input + channel_noise;
    out.mean = without_si ? linear_.decode_without_si(b, c.prior_mean, c.prior_variance, c.p_enc)
                          : linear_.decode(b, c.side_information, c.prior_mean, c.prior_variance,
                                           pz, c.p_enc);
  } else {
    out.channel_input = modulo_sensor_->encode(c.source, c.p_enc);
    const quadrature::PosteriorMoments posterior =
        modulo_controller_->moments(out.channel_input + channel_noise, c.side_information,
                                    c.prior_mean, c.prior_variance, pz, c.p_enc);
    out.mean = posterior.mean;
    out.variance = posterior.variance;
  }
  if (traits_.sends_innovation) out.mean = prediction + out.mean;
  return out;
}

}  // namespace modjscc::simulate
