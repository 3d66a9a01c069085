#include "modjscc/quadrature/power.hpp"

#include <algorithm>
#include <cmath>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/normal.hpp"

namespace modjscc::quadrature {

double encoder_power(const ModuloEncoder& encoder) {
  constexpr double support = 12.0;
  const double beta = encoder.beta();
  double power = 0.0;
  for (const Cell& cell : encoder.cells_covering(-support, support)) {
    const auto moments = normal::truncated_moments(cell.lower, cell.upper);
    const double mean_output = cell.offset + beta * moments.mean;
    power +=
        std::exp(moments.log_mass) * (mean_output * mean_output + beta * beta * moments.variance);
  }
  return power;
}

namespace {

// `encoder` itself when E[A^2] <= 1, else scaled down until the closed form gives <= 1.
ModuloEncoder capped_at_unit_power(const ModuloEncoder& encoder) {
  ModuloEncoder capped = encoder;
  double power = encoder_power(capped);
  for (int i = 0; i < 3 && power > 1.0; ++i) {
    capped = capped.scaled(1.0 / std::sqrt(power) * (1.0 - 1e-15));
    power = encoder_power(capped);
  }
  return capped;
}

}  // namespace

ModuloEncoder scaled_to_unit_power(const ModuloEncoder& encoder) {
  const double power = encoder_power(encoder);
  if (!(power > 0))
    throw invalid_parameter("power", power, "(0, inf): an encoder that sends nothing");
  const double gain = 1.0 / std::sqrt(power);
  if (gain * std::max(std::abs(encoder.alpha()), std::abs(encoder.beta())) >
      ModuloEncoder::max_coefficient)
    throw outside_supported_range(
        "E[A^2] = " + format_number(power) + " needs a gain of " + format_number(gain) +
        " to reach unit power, beyond coefficients of 1e6: outside the supported range");
  return capped_at_unit_power(encoder.scaled(gain));
}

}  // namespace modjscc::quadrature
