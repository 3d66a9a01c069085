#include "loop_model.hpp"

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

SensorPowerModel::SensorPowerModel(double sigma_w2) : noise_(sigma_w2) {
  moment_ << sigma_w2, 0, 0, 0;  // z_1 = (W_0, 0)
}

void SensorPowerModel::advance(const Eigen::Matrix2d& A, const Eigen::RowVector2d& assumed_gain,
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

LoopModel::LoopModel(const ControlSetup& setup, const SiModel& si, const SimulationOptions& options)
    : setup_(setup),
      si_(si),
      options_(options),
      traits_(scheme_traits(options)),
      randomized_scaling_(traits_.uses_scaling && options.scaling == Scaling::randomized),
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

double LoopModel::closed_form_filtered_variance(const SharedVariances& v) const {
  const double pz = noise_power(v.predicted);
  if (traits_.code == SensorCode::two_sided) return two_sided_.filtered_variance(v.predicted, pz);
  return linear_.filtered_variance(v.predicted, pz,
                                   traits_.sends_innovation ? v.predicted : v.power.state_power());
}

GainRange LoopModel::gain_range(int t) const {
  if (!worst_gains_.empty()) return {worst_gains_[t], other_gains_[t]};
  return {options_.gain_range.low * gain(t), options_.gain_range.high * gain(t)};
}

Assumption LoopModel::worst_case(int t) const {
  return {gain_range(t).worst,
          traits_.uses_reference ? options_.reference_range.high * options_.reference : 0.0};
}

Assumption LoopModel::assumption(int t, RandomStream& scaling) const {
  Assumption assumed = worst_case(t);
  if (randomized_scaling_) {
    const FactorRange& gains = options_.gain_range;
    if (worst_gains_.empty()) {
      assumed.gain = scaling.uniform(gains.low, gains.high) * gain(t);
    } else {  // a point of the segment between the two gains (vectors for Scheme 5)
      const GainRange range = gain_range(t);
      assumed.gain = range.worst + scaling.uniform(0.0, 1.0) * (range.other - range.worst);
    }
    if (traits_.uses_reference_range) {
      const FactorRange& references = options_.reference_range;
      assumed.reference = scaling.uniform(references.low, references.high) * options_.reference;
    }
  }
  return assumed;
}

void LoopModel::advance(SharedVariances& v, double filtered, const Assumption& assumed) const {
  v.power.advance(A_, assumed.gain, assumed.reference, filtered, v.eta_filtered);
  v.eta_filtered += filtered;
  const double lambda = setup_.lambda();
  v.predicted = lambda * lambda * filtered + setup_.sigma_w2();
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
  if (traits_.code == SensorCode::two_sided)
    return two_sided_estimate(x, y, channel_noise, prediction, predicted, pz);
  // Schemes 2-3 send the prediction error at P_{t|t-1}; Schemes 4-5 the state at P_{X_t}, and
  // decode it with the prediction as prior, or the authors' N(0, P_{X_t}).
  const CodedSource c = traits_.sends_innovation
                            ? CodedSource{x - prediction, predicted, y - prediction, 0.0, predicted}
                        : options_.decoder_prior == DecoderPrior::state_power
                            ? CodedSource{x, state_power, y, 0.0, state_power}
                            : CodedSource{x, state_power, y, prediction, predicted};
  StepEstimate out;
  if (traits_.code == SensorCode::linear) {
    out.channel_input = LinearSensor().encode(c.source, c.p_enc);
    out.mean = linear_.decode(out.channel_input + channel_noise, c.side_information, c.prior_mean,
                              c.prior_variance, pz, c.p_enc);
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
