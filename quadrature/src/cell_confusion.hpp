#pragma once
// Internal: the inner integral of the SDR engine (see sdr.cpp): at one value of the statistic e,
// the expected spread of the cell means under the posterior over cells given d.

#include <vector>

#include "cell_pairs.hpp"
#include "modjscc/quadrature/adaptive.hpp"
#include "modjscc/quadrature/trapezoid.hpp"

namespace modjscc::quadrature::detail {

struct ConfusionOptions {
  double relative = 1e-3;   ///< relative to the whole integrand at this e
  double absolute = 0.0;    ///< never finer than this (in the units of the integrand)
  bool bound_only = false;  ///< return the sum of the pair bounds (an upper bound) instead
};

/// Per-node sums of the joint grid (integrate_jointly).
struct GridScratch {
  std::vector<double> mass, moment1, moment2, pivot;
};

/// The buffers cell_confusion works in. It keeps nothing from one call to the next but their
/// capacity: a caller keeps one per thread to spare the allocations.
struct ConfusionScratch {
  std::vector<CellPair> pairs;
  std::size_t listed_pairs = 0;  ///< the pairs the last call listed: the measure of its work
  std::vector<SeparatedPair> closed_forms;  ///< per pair, when pairs are integrated one by one
  std::vector<double> exponents;            ///< per cell, the log weights near a node
  std::vector<double> weights;              ///< per cell, when all centres coincide
  GridScratch grid;
};

/// integral dd sum_k a_k N(d; c_k, S) (mu_k - mubar(d))^2, a_k = exp(log_weight_k),
/// mubar(d) = sum_k a_k N(d; c_k, S) mu_k / sum_k a_k N(d; c_k, S), with its error bound.
/// `spread` is S; `within` is the within-cell part of the integrand at this e (it sets the
/// relative scale). `components` is reordered and pruned in place.
Sample cell_confusion(std::vector<CellComponent>& components, double spread, double within,
                      const ConfusionOptions& options, ConfusionScratch& scratch);

// The two ways cell_confusion integrates the kept pairs, on cells sorted by centre with log
// weights <= 0 (exposed for the tests).

/// All pairs at once: sum_k p_k (mu_k - mubar)^2 over [span.from, span.to] by the uniform
/// trapezoidal rule, the first step 0.7 of the sharpest bump.
AdaptiveResult integrate_jointly(const std::vector<CellComponent>& cells, double spread,
                                 const PairSpan& span, const TrapezoidOptions& options,
                                 GridScratch& scratch);

/// One pair: (mu_i - mu_j)^2 p_i p_j / p over pair.mid +- pair.reach by the sinh-trapezoidal
/// rule about its crossing (starting coarser when its bound is near the tolerance).
/// `exponents` is scratch space.
AdaptiveResult integrate_pair(const std::vector<CellComponent>& cells, double spread,
                              const CellPair& pair, TrapezoidOptions options,
                              std::vector<double>& exponents);

}  // namespace modjscc::quadrature::detail
