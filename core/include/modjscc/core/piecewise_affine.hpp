#pragma once
/// \file
/// A general piecewise-affine encoder on the normalized source: breakpoints x_1 < ... < x_{K-1}
/// split the line into K pieces [x_{j-1}, x_j) (x_0 = -inf, x_K = +inf), and on piece j
/// f(x) = offset_j + slope_j x. The modulo encoder is the special case of equal cells, one slope
/// beta and offsets (alpha - beta) t_k; its better relatives (a slope per cell, unequal cells)
/// are the others.

#include <cstddef>
#include <vector>

#include "modjscc/core/encoder.hpp"

namespace modjscc {

/// One piece [lower, upper) of the line, where f(x) = offset + slope x.
struct AffinePiece {
  double lower;
  double upper;
  double offset;
  double slope;
};

class PiecewiseAffineEncoder {
 public:
  /// The most pieces an encoder has (the engines sum over all of them).
  static constexpr std::size_t max_pieces = 4096;
  /// The largest |slope| (as the modulo encoder's coefficients) and |offset|.
  static constexpr double max_slope = ModuloEncoder::max_coefficient;
  static constexpr double max_offset = 1e8;

  /// K = offsets.size() pieces: `breakpoints` (K - 1 of them, finite, strictly increasing) and,
  /// per piece, its offset and slope. Throws invalid_parameter naming the first bad entry (e.g.
  /// "breakpoints[2]") or the count that does not fit.
  PiecewiseAffineEncoder(const std::vector<double>& breakpoints, const std::vector<double>& offsets,
                         const std::vector<double>& slopes);

  /// The modulo encoder's cells that meet [-support, support] as pieces, the outermost two
  /// extended to infinity (they differ from it only beyond |x| = support: mass below 1e-25 at
  /// the default). Throws outside_supported_range beyond max_pieces cells.
  static PiecewiseAffineEncoder from_modulo(const ModuloEncoder& encoder, double support = 10.5);

  /// The pieces in increasing order of x.
  const std::vector<AffinePiece>& pieces() const noexcept { return pieces_; }
  /// The index of the piece holding x (finite, else invalid_parameter).
  std::size_t piece_index(double x) const;
  /// f(x).
  double operator()(double x) const;

  /// Whether f(-x) = -f(x) holds piece by piece, bit for bit (mirrored ends, negated offsets,
  /// equal slopes).
  bool is_odd() const noexcept;

  /// The same encoder with every offset and slope times `factor` (power times factor^2).
  PiecewiseAffineEncoder scaled(double factor) const;

 private:
  PiecewiseAffineEncoder() = default;
  std::vector<AffinePiece> pieces_;
};

}  // namespace modjscc
