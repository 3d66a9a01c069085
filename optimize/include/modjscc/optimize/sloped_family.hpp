#pragma once
/// \file
/// The sloped family, between the modulo family and the ceiling: the modulo encoder's equal
/// cells, with each central cell's own slope and offset (odd: cell -k mirrors cell k), as the
/// authors' code sketched with per-cell slopes. Searched from the modulo optimum by NLopt on the
/// exact engine; never below it.

#include <vector>

#include "modjscc/core/piecewise_affine.hpp"
#include "modjscc/core/setting.hpp"
#include "modjscc/optimize/encoder_search.hpp"

namespace modjscc::optimize {

struct SlopedFamilyOptions {
  Representative representative = Representative::lattice;  ///< of the modulo optimum
  /// Cells 1..central_cells on each side get their own offset and slope, cell 0 its own slope;
  /// the cells beyond keep the modulo optimum's. In [1, 32].
  int central_cells = 3;
  int polish_evaluations = 200;  ///< exact SDR evaluations of the search
  double polish_tolerance = 1e-6;
  double final_tolerance = 1e-10;
  bool parallel = true;
};

struct SlopedFamilyResult {
  EncoderSearchResult modulo;  ///< the modulo optimum it starts from
  /// The best map (unit power): the modulo optimum's cells with the central ones re-sloped.
  PiecewiseAffineEncoder encoder{{}, {0.0}, {0.0}};
  double delta = 0;  ///< the cells' width (the modulo optimum's)
  /// Cells 0..central_cells at unit power: f(x) = offset + slope x on cell k (offset 0 for k = 0).
  std::vector<double> offsets, slopes;
  double sdr = 0;  ///< exact SDR of `encoder`, to final_tolerance
  double sdr_error_estimate = 0;
  double power = 0;  ///< exact E[A^2] of `encoder`: <= 1
  long evaluations = 0;
  double seconds = 0;
};

/// The sloped family's best encoder in `setting`. Deterministic for any thread count. Throws
/// invalid_parameter for bad options.
SlopedFamilyResult optimize_sloped(const Setting& setting, const SlopedFamilyOptions& options = {});

}  // namespace modjscc::optimize
