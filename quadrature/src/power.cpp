#include "modjscc/quadrature/power.hpp"

#include <cmath>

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

}  // namespace modjscc::quadrature
