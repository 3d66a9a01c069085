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

/// What a piece's component needs that does not depend on b or on the prior's mean: the
/// channel's gain in x, the predictive and posterior spreads. One per piece, for a given prior
/// variance, scale and noise variance.
struct PieceLine {
  double gain;                 // slope / scale
  double predictive_variance;  // noise + gain^2 variance
  double half_log_predictive;  // log(predictive_variance) / 2
  double update;               // variance gain / predictive_variance
  double sd_post;              // sqrt(variance noise / predictive_variance)
};
/// Fills `lines` (cleared first, so a reused vector allocates nothing once large enough).
void piece_lines(const std::vector<AffinePiece>& pieces, const PieceObservation& seen,
                 std::vector<PieceLine>& lines);

/// Appends to `out` the components of pieces[first, last) at `seen` (lines from piece_lines at
/// the same variance, scale and noise). The log weights omit -log(2 pi)/2 and the SI evidence,
/// common to all pieces; components lighter than the heaviest by e^-40 are left out.
void add_piece_components(const std::vector<AffinePiece>& pieces,
                          const std::vector<PieceLine>& lines, std::size_t first, std::size_t last,
                          const PieceObservation& seen, std::vector<PieceComponent>& out);

/// The mixture's total log mass, mean and variance. Moments are summed about the heaviest
/// component's mean, so a variance far below the squared spread of the means stays exact.
struct MixtureMoments {
  double log_mass;
  double mean;
  double variance;
};
MixtureMoments mixture_moments(const std::vector<PieceComponent>& components);

}  // namespace modjscc::quadrature::detail
