#pragma once
// From a map sampled on the source grid to an odd piecewise-affine map the exact engine
// evaluates: the odd part of the samples, cut where they jump and where one line no longer
// follows them, a prior-weighted least-squares line per piece.

#include "mapping_iteration.hpp"
#include "modjscc/core/encoder.hpp"
#include "odd_map.hpp"

namespace modjscc::optimize::detail {

/// The fitted map, with at most `max_half_pieces` pieces on x > 0 (beyond them, the last piece
/// reaches infinity).
OddMap fit_odd_map(const GridMap& samples, int max_half_pieces);

/// The modulo encoder as an odd map: its cells meeting [0, support], the last one reaching
/// infinity (the two differ only beyond |x| = support).
OddMap odd_map_from_modulo(const ModuloEncoder& encoder, double support);

/// `map` sampled on `grid`'s nodes.
GridMap sampled(const PiecewiseAffineEncoder& map, GridMap grid);

}  // namespace modjscc::optimize::detail
