#include "modjscc/simulate/piecewise_codec.hpp"

#include <cmath>

#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::simulate {

double PiecewiseSensor::encode(double x, double p_enc) const {
  return encoder_(x / std::sqrt(require_positive("p_enc", p_enc)));
}

}  // namespace modjscc::simulate
