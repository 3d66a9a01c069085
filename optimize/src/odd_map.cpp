#include "odd_map.hpp"

namespace modjscc::optimize::detail {

PiecewiseAffineEncoder OddMap::encoder() const {
  const std::size_t m = pieces.size();
  std::vector<double> breakpoints, offsets, slopes;
  for (std::size_t k = m; k-- > 0;) {
    breakpoints.push_back(-pieces[k].start);
    offsets.push_back(-pieces[k].offset);
    slopes.push_back(pieces[k].slope);
  }
  offsets.push_back(0.0);
  slopes.push_back(central_slope);
  for (const OddPiece& piece : pieces) {
    breakpoints.push_back(piece.start);
    offsets.push_back(piece.offset);
    slopes.push_back(piece.slope);
  }
  return PiecewiseAffineEncoder(breakpoints, offsets, slopes);
}

bool OddMap::from_encoder(const PiecewiseAffineEncoder& encoder, OddMap& map) {
  const std::vector<AffinePiece>& p = encoder.pieces();
  if (p.size() % 2 != 1) return false;
  const std::size_t middle = p.size() / 2;
  if (p[middle].offset != 0 || p[middle].lower != -p[middle].upper) return false;
  map.central_slope = p[middle].slope;
  map.pieces.clear();
  for (std::size_t j = middle + 1; j < p.size(); ++j) {
    const AffinePiece& mirror = p[p.size() - 1 - j];
    if (mirror.upper != -p[j].lower || mirror.offset != -p[j].offset || mirror.slope != p[j].slope)
      return false;
    map.pieces.push_back({p[j].lower, p[j].offset, p[j].slope});
  }
  return true;
}

}  // namespace modjscc::optimize::detail
