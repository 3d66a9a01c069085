#include "modjscc/quadrature/trapezoid.hpp"

namespace modjscc::quadrature::detail {

SinhTable::SinhTable() {
  const double step = coarsest_step / (1 << max_level);
  const auto count = static_cast<std::size_t>(s_max / step) + 1;
  sinh_values.resize(count);
  cosh_values.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    sinh_values[k] = std::sinh(static_cast<double>(k) * step);
    cosh_values[k] = std::cosh(static_cast<double>(k) * step);
  }
}

const SinhTable& SinhTable::instance() {
  static const SinhTable table;
  return table;
}

}  // namespace modjscc::quadrature::detail
