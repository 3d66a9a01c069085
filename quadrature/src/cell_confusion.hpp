#pragma once
// Internal: the inner integral of the SDR engine (see sdr.cpp): at one value of the statistic e,
// the expected spread of the cell means under the posterior over cells given d.

#include <vector>

#include "modjscc/quadrature/adaptive.hpp"

namespace modjscc::quadrature::detail {

/// One cell as the inner integral sees it: given e, the statistic d is N(centre, S) for this
/// cell, which has weight exp(log_weight) and posterior mean `mean` of X.
struct CellComponent {
  double centre;
  double log_weight;
  double mean;
};

struct ConfusionOptions {
  double relative = 1e-3;   ///< relative to the whole integrand at this e
  double absolute = 0.0;    ///< never finer than this (in the units of the integrand)
  bool bound_only = false;  ///< return the sum of the pair bounds (an upper bound) instead
};

/// integral dd sum_k a_k N(d; c_k, S) (mu_k - mubar(d))^2, a_k = exp(log_weight_k),
/// mubar(d) = sum_k a_k N(d; c_k, S) mu_k / sum_k a_k N(d; c_k, S), with its error bound.
/// `spread` is S; `within` is the within-cell part of the integrand at this e (it sets the
/// relative scale). `components` is used as scratch space.
Sample cell_confusion(std::vector<CellComponent>& components, double spread, double within,
                      const ConfusionOptions& options);

}  // namespace modjscc::quadrature::detail
