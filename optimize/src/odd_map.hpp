#pragma once
// An odd piecewise-affine map (f(-x) = -f(x)) by its half on x >= 0: a central piece
// [-p_1, p_1) through the origin, then pieces [p_i, p_{i+1}) with their own offset and slope,
// the last one reaching infinity. Odd maps are what the search polishes: the Gaussian source
// and the SI are symmetric, every start is odd, and the iteration keeps a map odd.

#include <vector>

#include "modjscc/core/piecewise_affine.hpp"

namespace modjscc::optimize::detail {

struct OddPiece {
  double start;  ///< p_i > 0
  double offset;
  double slope;
};

struct OddMap {
  double central_slope = 1;
  std::vector<OddPiece> pieces;  ///< in increasing start

  /// The map on the whole line (2 pieces.size() + 1 pieces, mirrored bit for bit).
  PiecewiseAffineEncoder encoder() const;
  /// The odd half of `encoder` when it is odd (mirrored pieces, offset 0 in the middle piece).
  static bool from_encoder(const PiecewiseAffineEncoder& encoder, OddMap& map);
};

}  // namespace modjscc::optimize::detail
