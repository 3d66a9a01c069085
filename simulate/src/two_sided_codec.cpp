#include "modjscc/simulate/two_sided_codec.hpp"

#include <cmath>

#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::simulate {
namespace {

// P_Z || v and the SI's weight rho = v/(v + P_Z) in the two-sided innovation.
struct TwoSidedSplit {
  double rho, variance;
};
TwoSidedSplit two_sided_split(double prior_variance, double pz) {
  require_positive("prior_variance", prior_variance);
  require_positive("pz", pz);
  return {prior_variance / (prior_variance + pz), prior_variance * pz / (prior_variance + pz)};
}

}  // namespace

double TwoSidedSensor::encode(double x, double y, double prior_mean, double prior_variance,
                              double pz) const {
  const TwoSidedSplit split = two_sided_split(prior_variance, pz);
  return (x - prior_mean - split.rho * (y - prior_mean)) / std::sqrt(split.variance);
}

TwoSidedController::TwoSidedController(double snr) : snr_(require_positive("snr", snr)) {}

double TwoSidedController::decode(double b, double y, double prior_mean, double prior_variance,
                                  double pz) const {
  const TwoSidedSplit split = two_sided_split(prior_variance, pz);
  return prior_mean + split.rho * (y - prior_mean) + std::sqrt(split.variance) * b / (1 + 1 / snr_);
}

double TwoSidedController::filtered_variance(double prior_variance, double pz) const {
  return two_sided_split(prior_variance, pz).variance / (1 + snr_);
}

}  // namespace modjscc::simulate
