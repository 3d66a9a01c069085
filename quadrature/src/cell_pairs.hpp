#pragma once
// Internal: the pairs of cells of the inner integral (see cell_confusion.cpp), their bounds,
// which of them count, and the closed form of a well-separated pair.
//
// The cells passed here are sorted by centre, with log weights relative to the heaviest (<= 0).

#include <cstddef>
#include <vector>

namespace modjscc::quadrature::detail {

/// One cell as the inner integral sees it: given e, the statistic d is N(centre, S) for this
/// cell, which has weight exp(log_weight) and posterior mean `mean` of X.
struct CellComponent {
  double centre;
  double log_weight;
  double mean;
};

/// A pair of cells i < j, bounds on its contribution (mu_i - mu_j)^2 integral p_i p_j / p dd,
/// and where its bump lies in d.
struct CellPair {
  std::size_t i, j;
  double bound;       ///< upper bound of its contribution
  double envelope;    ///< its integrand is below envelope * N(d; mid, S)
  double difference;  ///< mu_i - mu_j
  double mid, reach;  ///< it is integrated over mid +- reach (reach: see fit_reaches)
  double crossing;    ///< where the two posteriors cross
  double width;       ///< scale of the bump there
};

/// Lists the pairs of `cells` into `pairs`, leaving out those whose bound falls below a cut far
/// under `least_absolute` (the finest absolute accuracy any caller can ask, relative to the
/// heaviest cell). Returns the summed bound of the pairs left out.
double list_pairs(const std::vector<CellComponent>& cells, double spread, double least_absolute,
                  std::vector<CellPair>& pairs);

/// Removes the pairs whose bound is at most `threshold`, adding their bounds to `error` (in
/// order, so the sum does not depend on how it is split).
void drop_pairs_below(double threshold, std::vector<CellPair>& pairs, double& error);

/// Where the kept pairs lie in d, and the narrowest of their bumps.
struct PairSpan {
  double from, to;
  double sharpest;
  bool neighbours_only;  ///< every pair is of adjacent cells
};

/// Sets each pair's reach so that its Gaussian envelope leaves at most `truncation` beyond
/// mid +- reach (and pulls its crossing into that range); returns the span of all of them.
PairSpan fit_reaches(std::vector<CellPair>& pairs, double spread, double truncation);

/// The closed form of a pair of well-separated neighbours (cells i and i + 1): `value`
/// overstates the pair's contribution by at most `bound`.
struct SeparatedPair {
  bool applies = false;  ///< the cells are far enough apart for the closed form
  double value = 0, bound = 0;
};

/// The closed form of integral p_i p_j / p dd for j = i + 1 (without the factor
/// (mu_i - mu_j)^2), with the bound that the other cells put on it; bounds below `tiny` are
/// summed in bulk. Does not apply when the gap is below 6 sqrt(S).
SeparatedPair separated_pair(const std::vector<CellComponent>& cells, std::size_t i, double spread,
                             double tiny);

/// The closed forms of the pairs in `pairs` (all neighbours) whose other cells leave them less
/// than `pair_budget`, scaled by (mu_i - mu_j)^2, into closed[p]; the others are marked as not
/// applying. Returns how many apply.
std::size_t find_closed_forms(const std::vector<CellComponent>& cells, double spread,
                              const std::vector<CellPair>& pairs, double pair_budget,
                              std::vector<SeparatedPair>& closed);

}  // namespace modjscc::quadrature::detail
