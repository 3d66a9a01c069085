#include "modjscc/core/encoder.hpp"

#include <cmath>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/normal.hpp"

namespace modjscc {

std::string to_string(Representative representative) {
  return representative == Representative::lattice ? "lattice" : "centroid";
}

Representative parse_representative(const std::string& text) {
  if (text == "lattice") return Representative::lattice;
  if (text == "centroid") return Representative::centroid;
  throw invalid_parameter::not_one_of("representative", text, {"lattice", "centroid"});
}

double modulo(double x, double delta) {
  return x - delta * std::nearbyint(x / delta);
}

ModuloEncoder::ModuloEncoder(double alpha, double beta, double delta, Representative representative)
    : alpha_(require_closed_interval("alpha", alpha, -max_coefficient, max_coefficient)),
      beta_(require_closed_interval("beta", beta, -max_coefficient, max_coefficient)),
      delta_(require_positive("delta", delta)),
      representative_(representative) {}

long ModuloEncoder::cell_index(double x) const {
  const double cell = std::nearbyint(require_finite("x", x) / delta_);
  // Beyond 2^52 cells x/Delta has no fractional part left: the residual is not representable.
  if (!(std::abs(cell) < 0x1p52))
    throw outside_supported_range("x = " + format_number(x) + " lies " + format_number(cell) +
                                  " cells of width " + format_number(delta_) +
                                  " out: beyond 2^52 cells the modulo residual is lost");
  // round-half-to-even matches [x]_Delta = x - Delta*round(x/Delta) at the (measure-zero) ends.
  return static_cast<long>(cell);
}

double ModuloEncoder::representative_point(long k) const {
  if (representative_ == Representative::lattice || k == 0) return static_cast<double>(k) * delta_;
  return gaussian_centroid(cell_lower(k), cell_upper(k));
}

std::vector<Cell> ModuloEncoder::cells_covering(double lower, double upper, long max_cells) const {
  const double first = std::nearbyint(lower / delta_), last = std::nearbyint(upper / delta_);
  if (!(last - first + 1 <= static_cast<double>(max_cells)))
    throw outside_supported_range("delta = " + format_number(delta_) + " partitions [" +
                                  format_number(lower) + ", " + format_number(upper) +
                                  "] into more than " + std::to_string(max_cells) +
                                  " cells: outside supported range");
  std::vector<Cell> cells;
  cells.reserve(static_cast<std::size_t>(last - first + 1));
  for (long k = static_cast<long>(first); k <= static_cast<long>(last); ++k)
    cells.push_back({k, cell_lower(k), cell_upper(k), offset(k)});
  return cells;
}

ModuloEncoder ModuloEncoder::scaled(double factor) const {
  return ModuloEncoder(alpha_ * factor, beta_ * factor, delta_, representative_);
}

double gaussian_centroid(double lower, double upper) {
  return normal::truncated_moments(lower, upper).mean;
}

}  // namespace modjscc
