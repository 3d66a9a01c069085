#include "piece_mixture.hpp"

#include <algorithm>
#include <cmath>

#include "mixture_sum.hpp"
#include "modjscc/core/normal.hpp"

namespace modjscc::quadrature::detail {

namespace {

// Components lighter than the heaviest by this factor in log (e^-40 = 4e-18) change no
// moment beyond roundoff: they are left out before their truncated moments are computed.
constexpr double negligible_log_weight = 40.0;

struct PieceGaussian {
  double log_weight;    // of the untruncated Gaussian
  double mean, sd;      // of x on the piece's line, before truncation
  double lower, upper;  // the piece's ends in sd units about the mean
  double bound;         // an upper bound of the truncated log weight
};

}  // namespace

void piece_lines(const std::vector<AffinePiece>& pieces, const PieceObservation& seen,
                 std::vector<PieceLine>& lines) {
  lines.clear();
  for (const AffinePiece& piece : pieces) {
    // b = c_j + g x + N on the piece, g the slope in x: predictive N(b; c_j + g mean, s_j^2),
    // whose normalization differs between pieces of different slopes.
    const double gain = piece.slope / seen.scale;
    const double predictive = seen.noise_variance + gain * gain * seen.variance;
    lines.push_back({gain, predictive, 0.5 * std::log(predictive),
                     seen.variance * gain / predictive,
                     std::sqrt(seen.variance * seen.noise_variance / predictive)});
  }
}

void add_piece_components(const std::vector<AffinePiece>& pieces,
                          const std::vector<PieceLine>& lines, std::size_t first, std::size_t last,
                          const PieceObservation& seen, std::vector<PieceComponent>& out) {
  thread_local std::vector<PieceGaussian> gaussians;
  gaussians.clear();
  std::size_t heaviest = 0;
  for (std::size_t j = first; j < last; ++j) {
    const AffinePiece& piece = pieces[j];
    const PieceLine& line = lines[j];
    const double residual = seen.b - piece.offset - line.gain * seen.mean;
    const double m = seen.mean + line.update * residual;
    PieceGaussian g{
        -0.5 * residual * residual / line.predictive_variance - line.half_log_predictive,
        m,
        line.sd_post,
        (seen.scale * piece.lower - m) / line.sd_post,
        (seen.scale * piece.upper - m) / line.sd_post,
        0.0};
    // The standard normal's mass beyond t >= 0 is at most exp(-t^2/2) / 2.
    const double outside = g.lower > 0 ? g.lower : (g.upper < 0 ? -g.upper : 0.0);
    g.bound = g.log_weight - 0.5 * outside * outside;
    if (gaussians.empty() || g.bound > gaussians[heaviest].bound) heaviest = gaussians.size();
    gaussians.push_back(g);
  }
  if (gaussians.empty()) return;
  // The component of the largest bound weighs at most as much as the heaviest one.
  const PieceGaussian& lead = gaussians[heaviest];
  const double floor = lead.log_weight +
                       normal::truncated_moments(lead.lower, lead.upper).log_mass -
                       negligible_log_weight;
  for (const PieceGaussian& g : gaussians) {
    if (g.bound < floor) continue;
    const auto t = normal::truncated_moments(g.lower, g.upper);
    out.push_back({g.log_weight + t.log_mass, g.mean + g.sd * t.mean, g.sd * g.sd * t.variance});
  }
}

MixtureMoments mixture_moments(const std::vector<PieceComponent>& components) {
  const auto heaviest = std::max_element(
      components.begin(), components.end(),
      [](const PieceComponent& a, const PieceComponent& b) { return a.log_weight < b.log_weight; });
  MixtureSum sum;
  if (heaviest != components.end()) sum.pivot = heaviest->mean, sum.log_max = heaviest->log_weight;
  for (const PieceComponent& c : components) sum.add(c.log_weight, c.mean, c.variance);
  const double mean_offset = sum.first / sum.mass;
  return {sum.log_max + std::log(sum.mass), sum.pivot + mean_offset,
          std::max(0.0, sum.second / sum.mass - mean_offset * mean_offset)};
}

}  // namespace modjscc::quadrature::detail
