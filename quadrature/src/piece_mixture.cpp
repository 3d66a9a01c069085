#include "piece_mixture.hpp"

#include <algorithm>
#include <cmath>

#include "mixture_sum.hpp"
#include "modjscc/core/normal.hpp"

namespace modjscc::quadrature::detail {

void add_piece_components(const std::vector<AffinePiece>& pieces, std::size_t first,
                          std::size_t last, const PieceObservation& seen,
                          std::vector<PieceComponent>& out) {
  for (std::size_t j = first; j < last; ++j) {
    const AffinePiece& piece = pieces[j];
    // b = c_j + g x + N on the piece, g the slope in x: predictive N(b; c_j + g mean, s_j^2),
    // whose normalization differs between pieces of different slopes.
    const double gain = piece.slope / seen.scale;
    const double predictive_variance = seen.noise_variance + gain * gain * seen.variance;
    const double v_post = seen.variance * seen.noise_variance / predictive_variance;
    const double sd_post = std::sqrt(v_post);
    const double residual = seen.b - piece.offset - gain * seen.mean;
    const double m = seen.mean + seen.variance * gain / predictive_variance * residual;
    const auto t = normal::truncated_moments((seen.scale * piece.lower - m) / sd_post,
                                             (seen.scale * piece.upper - m) / sd_post);
    out.push_back(
        {-0.5 * (residual * residual / predictive_variance + std::log(predictive_variance)) +
             t.log_mass,
         m + sd_post * t.mean, v_post * t.variance});
  }
}

MixtureMoments mixture_moments(const std::vector<PieceComponent>& components) {
  const auto heaviest = std::max_element(
      components.begin(), components.end(),
      [](const PieceComponent& a, const PieceComponent& b) { return a.log_weight < b.log_weight; });
  MixtureSum sum;
  if (heaviest != components.end()) sum.pivot = heaviest->mean;
  for (const PieceComponent& c : components) sum.add(c.log_weight, c.mean, c.variance);
  const double mean_offset = sum.first / sum.mass;
  return {sum.log_max + std::log(sum.mass), sum.pivot + mean_offset,
          std::max(0.0, sum.second / sum.mass - mean_offset * mean_offset)};
}

}  // namespace modjscc::quadrature::detail
