#pragma once
// The Akyol–Viswanatha–Rose–Ramstad iteration for a zero-delay encoder with decoder SI, on a
// source grid: the decoder is the posterior mean given the encoder, the encoder at each source
// point minimizes the expected distortion plus lambda times power given the decoder, lambda is
// tuned so that E[A^2] = 1, and the SNR is raised step by step to the target (noisy-channel
// relaxation). A local method: its result depends on the starting map.

#include <functional>
#include <vector>

namespace modjscc::optimize::detail {

/// An encoder sampled on the symmetric source grid x_i = (i - (n-1)/2) dx of the normalized
/// source X ~ N(0, 1).
struct GridMap {
  double dx = 0;
  std::vector<double> values;  ///< f(x_i)
  double x(std::size_t i) const {
    return (static_cast<double>(i) - 0.5 * static_cast<double>(values.size() - 1)) * dx;
  }
};

struct IterationOptions {
  /// Source grid: |x| <= reach, step min(max_step, sd(Z)/4) but no more than max_points points.
  double reach = 6.0;
  double max_step = 0.02;
  int max_points = 2001;
  /// Channel-output grid: step sd(N)/4 over |b| <= max_amplitude + 5 sd(N), at most this many.
  int max_outputs = 1601;
  /// Encoder values are confined to |f| <= max_amplitude.
  double max_amplitude = 4.5;
  /// Relaxation: SNRs from the target minus relaxation_db up to the target in steps of
  /// relaxation_step_db (0 for none), at most iterations_per_snr iterations at each, stopping
  /// earlier when the grid distortion changes by less than `tolerance` (relative).
  double relaxation_db = 0;
  double relaxation_step_db = 2.5;
  int iterations_per_snr = 25;
  double tolerance = 1e-5;
};

struct IterationResult {
  GridMap map;         ///< the encoder at the end, at unit power on the grid
  double distortion;   ///< its grid estimate of D (units of P_X)
  int iterations = 0;  ///< encoder updates in all stages
};

/// The source grid the iteration uses for SI noise ratio s2.
GridMap source_grid(double s2, const IterationOptions& options);

/// Iterates from `start` (sampled on source_grid(s2, options); any power: it is rescaled) at
/// SI noise ratio s2 = P_Z/P_X up to channel SNR `snr` (linear).
IterationResult iterate_mapping(const GridMap& start, double s2, double snr,
                                const IterationOptions& options);

}  // namespace modjscc::optimize::detail
