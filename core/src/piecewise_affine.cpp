#include "modjscc/core/piecewise_affine.hpp"

#include <algorithm>
#include <string>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/normal.hpp"

namespace modjscc {
namespace {

std::string entry(const char* name, std::size_t i) {
  return std::string(name) + "[" + std::to_string(i) + "]";
}

}  // namespace

PiecewiseAffineEncoder::PiecewiseAffineEncoder(const std::vector<double>& breakpoints,
                                               const std::vector<double>& offsets,
                                               const std::vector<double>& slopes) {
  const std::size_t count = offsets.size();
  if (count < 1 || count > max_pieces)
    throw invalid_parameter("pieces", static_cast<double>(count),
                            "[1, " + std::to_string(max_pieces) + "] (the offsets' count)");
  if (slopes.size() != count)
    throw invalid_parameter("slopes", static_cast<double>(slopes.size()),
                            "{" + std::to_string(count) + "}: one slope per offset");
  if (breakpoints.size() + 1 != count)
    throw invalid_parameter("breakpoints", static_cast<double>(breakpoints.size()),
                            "{" + std::to_string(count - 1) + "}: one fewer than the pieces");
  for (std::size_t i = 0; i < breakpoints.size(); ++i) {
    require_finite(entry("breakpoints", i), breakpoints[i]);
    if (i > 0 && !(breakpoints[i] > breakpoints[i - 1]))
      throw invalid_parameter(
          entry("breakpoints", i), breakpoints[i],
          "(" + format_number(breakpoints[i - 1]) + ", inf): breakpoints increase strictly");
  }
  pieces_.reserve(count);
  for (std::size_t j = 0; j < count; ++j) {
    require_closed_interval(entry("offsets", j), offsets[j], -max_offset, max_offset);
    require_closed_interval(entry("slopes", j), slopes[j], -max_slope, max_slope);
    pieces_.push_back({j == 0 ? -normal::infinity : breakpoints[j - 1],
                       j + 1 == count ? normal::infinity : breakpoints[j], offsets[j], slopes[j]});
  }
}

PiecewiseAffineEncoder PiecewiseAffineEncoder::from_modulo(const ModuloEncoder& encoder,
                                                           double support) {
  require_positive("support", support);
  const std::vector<Cell> cells =
      encoder.cells_covering(-support, support, static_cast<long>(max_pieces));
  PiecewiseAffineEncoder piecewise;
  for (const Cell& cell : cells)
    piecewise.pieces_.push_back({cell.lower, cell.upper, cell.offset, encoder.beta()});
  piecewise.pieces_.front().lower = -normal::infinity;
  piecewise.pieces_.back().upper = normal::infinity;
  return piecewise;
}

std::size_t PiecewiseAffineEncoder::piece_index(double x) const {
  require_finite("x", x);
  // The first piece whose upper end lies above x: pieces are [lower, upper).
  const auto piece = std::upper_bound(pieces_.begin(), pieces_.end(), x,
                                      [](double v, const AffinePiece& p) { return v < p.upper; });
  return static_cast<std::size_t>(piece - pieces_.begin());
}

double PiecewiseAffineEncoder::operator()(double x) const {
  const AffinePiece& piece = pieces_[piece_index(x)];
  return piece.offset + piece.slope * x;
}

bool PiecewiseAffineEncoder::is_odd() const noexcept {
  for (std::size_t j = 0, k = pieces_.size() - 1; j <= k; ++j, --k) {
    const AffinePiece &low = pieces_[j], &high = pieces_[k];
    if (low.lower != -high.upper || low.offset != -high.offset || low.slope != high.slope)
      return false;
    if (k == 0) break;
  }
  return true;
}

PiecewiseAffineEncoder PiecewiseAffineEncoder::scaled(double factor) const {
  PiecewiseAffineEncoder out = *this;
  for (AffinePiece& piece : out.pieces_) {
    piece.offset =
        require_closed_interval("offset", piece.offset * factor, -max_offset, max_offset);
    piece.slope = require_closed_interval("slope", piece.slope * factor, -max_slope, max_slope);
  }
  return out;
}

}  // namespace modjscc
