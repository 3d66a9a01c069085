#include "modjscc/simulate/linear_codec.hpp"

#include <cmath>

#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::simulate {

double LinearSensor::encode(double x, double p_enc) const {
  return x / std::sqrt(require_positive("p_enc", p_enc));
}

LinearController::LinearController(double snr) : snr_(require_positive("snr", snr)) {}

double LinearController::filtered_variance(double prior_variance, double pz, double p_enc) const {
  require_positive("prior_variance", prior_variance);
  require_positive("pz", pz);
  require_positive("p_enc", p_enc);
  return 1 / (1 / prior_variance + 1 / pz + snr_ / p_enc);
}

double LinearController::decode(double b, double y, double prior_mean, double prior_variance,
                                double pz, double p_enc) const {
  return filtered_variance(prior_variance, pz, p_enc) *
         (prior_mean / prior_variance + y / pz + b * snr_ / std::sqrt(p_enc));
}

}  // namespace modjscc::simulate
