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
  if (!(pz > 0)) throw invalid_parameter("pz", pz, "(0, inf]");  // inf: no SI
  require_positive("p_enc", p_enc);
  return 1 / (1 / prior_variance + 1 / pz + snr_ / p_enc);
}

double LinearController::decode(double b, double y, double prior_mean, double prior_variance,
                                double pz, double p_enc) const {
  const double si_term = std::isinf(pz) ? 0.0 : y / pz;  // no SI
  return filtered_variance(prior_variance, pz, p_enc) *
         (prior_mean / prior_variance + si_term + b * snr_ / std::sqrt(p_enc));
}

}  // namespace modjscc::simulate
