#include "modjscc/simulate/linear_codec.hpp"

#include <cmath>

#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::simulate {

double LinearSensor::encode(double x, double p_enc) const {
  return x / std::sqrt(require_positive("p_enc", p_enc));
}

LinearController::LinearController(double snr) : snr_(require_positive("snr", snr)) {}

double LinearController::filtered_variance(double prior_variance, double pz, double p_enc) const {
  require_positive("pz", pz);
  return posterior_variance(prior_variance, 1 / pz, p_enc);
}

double LinearController::filtered_variance_without_si(double prior_variance, double p_enc) const {
  return posterior_variance(prior_variance, 0.0, p_enc);
}

double LinearController::posterior_variance(double prior_variance, double si_precision,
                                            double p_enc) const {
  require_positive("prior_variance", prior_variance);
  require_positive("p_enc", p_enc);
  return 1 / (1 / prior_variance + si_precision + snr_ / p_enc);
}

double LinearController::decode(double b, double y, double prior_mean, double prior_variance,
                                double pz, double p_enc) const {
  return filtered_variance(prior_variance, pz, p_enc) *
         (prior_mean / prior_variance + y / pz + b * snr_ / std::sqrt(p_enc));
}

double LinearController::decode_without_si(double b, double prior_mean, double prior_variance,
                                           double p_enc) const {
  return filtered_variance_without_si(prior_variance, p_enc) *
         (prior_mean / prior_variance + b * snr_ / std::sqrt(p_enc));
}

}  // namespace modjscc::simulate
