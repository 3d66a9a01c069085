#pragma once
// The posterior of X given (b, y) for a piecewise-affine encoder, as a mixture with one truncated
// Gaussian per piece: shared by the per-sample decoder and the SDR engine.

#include <vector>

#include "modjscc/core/piecewise_affine.hpp"

namespace modjscc::quadrature::detail {

/// One piece's share of the posterior: log of its joint mass (up to a constant common to all
/// pieces), and the mean and variance of X on it.
struct PieceComponent {
  double log_weight;
  double mean;
  double variance;
};

/// Prior times SI in x, N(x; mean, variance), and the channel b = f(x / scale) + N, N of
/// variance noise_variance.
struct PieceObservation {
  double mean;
  double variance;
  double scale;
  double noise_variance;
  double b;
};

/// Appends to `out` the components of pieces[first, last) at `seen`. The log weights omit
/// -log(2 pi)/2 and the SI evidence, common to all pieces.
void add_piece_components(const std::vector<AffinePiece>& pieces, std::size_t first,
                          std::size_t last, const PieceObservation& seen,
                          std::vector<PieceComponent>& out);

/// The mixture's total log mass, mean and variance. Moments are summed about the heaviest
/// component's mean, so a variance far below the squared spread of the means stays exact.
struct MixtureMoments {
  double log_mass;
  double mean;
  double variance;
};
MixtureMoments mixture_moments(const std::vector<PieceComponent>& components);

}  // namespace modjscc::quadrature::detail
