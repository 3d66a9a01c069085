#pragma once
/// \file
/// The ceiling: a locally optimal power-constrained scalar encoder for the MMSE decoder with
/// SI, found by the Akyol–Viswanatha–Rose–Ramstad iteration (decoder = posterior mean, encoder =
/// per-point argmin of distortion plus lambda times power, noisy-channel relaxation) on a source
/// grid, fitted by an odd piecewise-affine map and polished with NLopt on the exact engine.
/// The SDR reported is the exact engine's for the map reported. It is a local optimum found by
/// a stated method from stated starts, not a proof of optimality: the two-sided bound remains
/// the only proven bound.

#include <string>
#include <vector>

#include "modjscc/core/piecewise_affine.hpp"
#include "modjscc/core/setting.hpp"
#include "modjscc/optimize/encoder_search.hpp"

namespace modjscc::optimize {

struct ScalarMappingOptions {
  /// The most pieces of the maps the search fits (odd: 2 m + 1 pieces with m on each side), in
  /// [1, PiecewiseAffineEncoder::max_pieces]. The modulo optimum, when nothing beats it, is
  /// reported with all its cells within |x| <= 10.5.
  int max_pieces = 129;
  /// Source grid of the iteration: points (odd, at least 201) over |x| <= 6.
  int grid_points = 2001;
  /// Relaxation of the linear start: from the target SNR minus this, in 2.5 dB steps.
  double relaxation_db = 15;
  /// How many of the fitted starts are polished (the best by SDR), with how many exact SDR
  /// evaluations each, at which accuracy; the reported SDR is evaluated at final_tolerance.
  int polished_starts = 1;
  int polish_evaluations = 100;
  /// Pieces whose parameters the polish moves (the innermost; the rest stay as fitted).
  int polished_pieces = 4;
  double polish_tolerance = 1e-6;
  double final_tolerance = 1e-10;
  /// OpenMP inside the iteration and each SDR (the result does not depend on the thread count).
  bool parallel = true;
};

/// One start of the search and what became of it.
struct MappingStart {
  std::string name;       ///< "linear", "modulo", "sawtooth 0.7x", ...
  double sdr_fitted = 0;  ///< SDR of its fitted map (unit power), to polish_tolerance
  double sdr = 0;         ///< SDR after the polish (= sdr_fitted if not polished), the same
  int pieces = 0;         ///< pieces of its map
  int iterations = 0;     ///< encoder updates of the grid iteration
  long evaluations = 0;   ///< exact SDR evaluations of its polish
  bool polished = false;
};

struct ScalarMappingResult {
  /// The best map (unit power; the modulo optimum itself when no start beats it).
  PiecewiseAffineEncoder encoder{{}, {0.0}, {0.0}};
  std::string best_start;  ///< the start it came from ("modulo optimum" for the latter)
  double sdr = 0;          ///< exact SDR of `encoder`, to final_tolerance
  double sdr_error_estimate = 0;
  double power = 0;                                     ///< E[A^2] of `encoder`, exact: <= 1
  EncoderSearchResult modulo_lattice, modulo_centroid;  ///< the modulo optima
  std::vector<MappingStart> starts;
  double seconds = 0;

  /// The better of the two modulo optima's SDR.
  double sdr_modulo() const { return std::max(modulo_lattice.sdr, modulo_centroid.sdr); }
};

/// The ceiling search in `setting`. Deterministic for any thread count. Throws invalid_parameter
/// for bad options.
ScalarMappingResult best_scalar_mapping(const Setting& setting,
                                        const ScalarMappingOptions& options = {});

}  // namespace modjscc::optimize
