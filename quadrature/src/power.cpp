#include "modjscc/quadrature/power.hpp"

#include <algorithm>
#include <cmath>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/normal.hpp"

namespace modjscc::quadrature {

namespace {

// E[(offset + slope Xn)^2; lower <= Xn < upper] = P ((offset + slope mu)^2 + slope^2 var), with
// the truncated moments mu, var: non-negative, no cancellation.
double piece_power(double lower, double upper, double offset, double slope) {
  const auto moments = normal::truncated_moments(lower, upper);
  const double mean_output = offset + slope * moments.mean;
  return std::exp(moments.log_mass) *
         (mean_output * mean_output + slope * slope * moments.variance);
}

}  // namespace

double encoder_power(const ModuloEncoder& encoder) {
  constexpr double support = 12.0;
  double power = 0.0;
  for (const Cell& cell : encoder.cells_covering(-support, support))
    power += piece_power(cell.lower, cell.upper, cell.offset, encoder.beta());
  return power;
}

double encoder_power(const PiecewiseAffineEncoder& encoder) {
  double power = 0.0;
  for (const AffinePiece& piece : encoder.pieces())
    power += piece_power(piece.lower, piece.upper, piece.offset, piece.slope);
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
