#include "cell_confusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

// The integrand in d is sum_k p_k (mu_k - mubar)^2 = sum_{i<j} (mu_i - mu_j)^2 p_i p_j / p with
// p_k = a_k N(d; c_k, S) and p = sum_k p_k: exactly a sum over pairs of cells, each bounded
// from above (cell_pairs.cpp). Pairs whose bounds are negligible are dropped, their bounds
// joining the error. Each other pair is one bump where the two weights cross, of width
// ~ 2S/gap with exponential tails: integrated pair by pair with the sinh-trapezoidal rule (or
// in closed form when the two cells are far apart), or, when many overlapping pairs count, all
// at once with the uniform trapezoidal rule, whose Gaussians follow a recurrence along the grid.

namespace modjscc::quadrature::detail {
namespace {

constexpr double negligible_log_ratio = 46.0;  // terms below e^-46 of the largest are skipped
constexpr double inv_sqrt_2pi = 0.39894228040143267794;
// On the joint grid a cell's Gaussian is followed until it falls below e^-60 of the heaviest
// cell (weights are relative to it): what is left is far below any tolerance asked.
constexpr double negligible_weight = 8.75651076269652e-27;

// The log weights log p_k(d) of the cells near d, walking outwards from [low, high]: cells are
// sorted by centre and their log weights are <= 0, so the first one below the running maximum
// minus 46 on Gaussian distance alone ends the walk.
struct NearbyWeights {
  const std::vector<CellComponent>& cells;
  double inv_two_spread;
  std::vector<double>& exponents;  // log p_k(d) for k in [first, last]
  std::size_t first = 0, last = 0;
  double max = 0;

  void at(double d, std::size_t low, std::size_t high) {
    auto exponent = [&](std::size_t k) {
      const double offset = d - cells[k].centre;
      return cells[k].log_weight - offset * offset * inv_two_spread;
    };
    max = -std::numeric_limits<double>::infinity();
    for (std::size_t k = low; k <= high; ++k) max = std::max(max, exponents[k] = exponent(k));
    auto reachable = [&](std::size_t k) {
      const double offset = d - cells[k].centre;
      return -offset * offset * inv_two_spread >= max - negligible_log_ratio;
    };
    while (low > 0 && reachable(low - 1)) {
      --low;
      max = std::max(max, exponents[low] = exponent(low));
    }
    while (high + 1 < cells.size() && reachable(high + 1)) {
      ++high;
      max = std::max(max, exponents[high] = exponent(high));
    }
    first = low;
    last = high;
  }
};

// sum_k p_k (mu_k - mubar)^2 on the grid first + m*step, m < nodes. Each cell's Gaussian follows
// a two-multiplication recurrence outwards from its centre (no exp per node), and the spread is
// accumulated about the mean of the cell nearest each node (no cancellation).
void spread_on_grid(const std::vector<CellComponent>& cells, double spread, double first,
                    double step, long nodes, double* values, GridScratch& scratch) {
  std::vector<double>&mass = scratch.mass, &moment1 = scratch.moment1, &moment2 = scratch.moment2,
  &pivot = scratch.pivot;  // per node
  for (auto* v : {&mass, &moment1, &moment2, &pivot})
    v->assign(static_cast<std::size_t>(nodes), 0.0);
  std::size_t nearest = 0;
  for (long m = 0; m < nodes; ++m) {
    const double d = first + static_cast<double>(m) * step;
    while (nearest + 1 < cells.size() &&
           std::abs(cells[nearest + 1].centre - d) < std::abs(cells[nearest].centre - d))
      ++nearest;
    pivot[m] = cells[nearest].mean;
  }
  const double inv_two_spread = 0.5 / spread;
  const double decay = std::exp(-step * step / spread);
  for (const CellComponent& c : cells) {
    const long start =
        std::clamp(static_cast<long>(std::lround((c.centre - first) / step)), 0L, nodes - 1);
    const double offset = first + static_cast<double>(start) * step - c.centre;
    const double peak = std::exp(c.log_weight - offset * offset * inv_two_spread);
    for (int direction : {+1, -1}) {
      double weight = peak;
      double ratio = std::exp(-(2.0 * direction * offset * step + step * step) * inv_two_spread);
      long m = start;
      if (direction < 0) {
        if (m == 0) continue;
        weight *= ratio;
        ratio *= decay;
        --m;
      }
      for (; m >= 0 && m < nodes && weight > negligible_weight; m += direction) {
        const double deviation = c.mean - pivot[m];
        mass[m] += weight;
        moment1[m] += weight * deviation;
        moment2[m] += weight * deviation * deviation;
        weight *= ratio;
        ratio *= decay;
      }
    }
  }
  const double norm = inv_sqrt_2pi / std::sqrt(spread);
  for (long m = 0; m < nodes; ++m)
    values[m] =
        mass[m] > 0 ? norm * std::max(0.0, moment2[m] - moment1[m] * moment1[m] / mass[m]) : 0.0;
}

// Drops the cells below e^-46 of the heaviest, sorts the others by centre and makes their log
// weights relative to the heaviest (so <= 0); returns the heaviest log weight.
double normalise_cells(std::vector<CellComponent>& cells) {
  double log_max = -std::numeric_limits<double>::infinity();
  for (const auto& c : cells) log_max = std::max(log_max, c.log_weight);
  cells.erase(std::remove_if(cells.begin(), cells.end(),
                             [&](const CellComponent& c) {
                               return c.log_weight < log_max - negligible_log_ratio;
                             }),
              cells.end());
  std::sort(cells.begin(), cells.end(),
            [](const CellComponent& a, const CellComponent& b) { return a.centre < b.centre; });
  for (auto& c : cells) c.log_weight -= log_max;
  return log_max;
}

// When all cells share one centre, d carries no information about the cell (alpha = beta):
// the spread of the means is a plain weighted sum. `weights` is scratch space.
double spread_of_means(const std::vector<CellComponent>& cells, std::vector<double>& weights) {
  weights.clear();
  double mass = 0, first = 0;
  for (const auto& c : cells) {
    weights.push_back(std::exp(c.log_weight));
    mass += weights.back();
    first += weights.back() * c.mean;
  }
  const double mean = first / mass;
  double sum = 0;
  for (std::size_t k = 0; k < cells.size(); ++k)
    sum += weights[k] * (cells[k].mean - mean) * (cells[k].mean - mean);
  return sum;
}

// Pair by pair, into `total` in pair order: the closed form where it applies (it overstates by
// at most its bound, so the middle of that range is taken), else the sinh rule.
void integrate_pairwise(const std::vector<CellComponent>& cells, double spread,
                        const std::vector<CellPair>& pairs,
                        const std::vector<SeparatedPair>& closed_forms,
                        const TrapezoidOptions& options, std::vector<double>& exponents,
                        Sample& total) {
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const SeparatedPair& closed = closed_forms[p];
    if (closed.applies) {
      total.value += closed.value - 0.5 * closed.bound;
      total.error += 0.5 * closed.bound;
      continue;
    }
    const AdaptiveResult r = integrate_pair(cells, spread, pairs[p], options, exponents);
    total.value += r.value;
    total.error += r.error;
  }
}

}  // namespace

AdaptiveResult integrate_jointly(const std::vector<CellComponent>& cells, double spread,
                                 const PairSpan& span, const TrapezoidOptions& options,
                                 GridScratch& scratch) {
  auto grid = [&](double first, double step, long nodes, double* values) {
    spread_on_grid(cells, spread, first, step, nodes, values, scratch);
  };
  return integrate_trapezoid(grid, span.from, span.to, 0.7 * span.sharpest, options);
}

AdaptiveResult integrate_pair(const std::vector<CellComponent>& cells, double spread,
                              const CellPair& pair, TrapezoidOptions options,
                              std::vector<double>& exponents) {
  exponents.resize(cells.size());
  NearbyWeights weights{cells, 0.5 / spread, exponents};
  const double norm = inv_sqrt_2pi / std::sqrt(spread);
  // (mu_i - mu_j)^2 p_i p_j / p at d. The weights are at most 1 (log weights <= 0), so they
  // are exponentiated directly; below e^-700 everything is negligible.
  auto pair_term = [&](double d) {
    weights.at(d, pair.i, pair.j);
    const double q_i = exponents[pair.i], q_j = exponents[pair.j];
    if (q_i + q_j - 2 * weights.max < -2 * negligible_log_ratio || weights.max < -700) return 0.0;
    double mass = 0;
    for (std::size_t k = weights.first; k <= weights.last; ++k) {
      exponents[k] = exponents[k] > weights.max - negligible_log_ratio ? std::exp(exponents[k]) : 0;
      mass += exponents[k];
    }
    return norm * pair.difference * pair.difference * exponents[pair.i] * exponents[pair.j] / mass;
  };
  // A pair near the drop threshold needs few digits: start coarser.
  options.initial_level = pair.bound < 1e4 * options.absolute_tolerance ? -1 : 0;
  return integrate_sinh_trapezoid(pair_term, pair.crossing, pair.width, pair.mid - pair.reach,
                                  pair.mid + pair.reach, options);
}

Sample cell_confusion(std::vector<CellComponent>& components, double spread, double within,
                      const ConfusionOptions& options, ConfusionScratch& scratch) {
  scratch.listed_pairs = 0;
  if (components.size() < 2) return {0.0, 0.0};
  // From here on, weights are relative to the largest one; `scale` restores it.
  const double scale = std::exp(normalise_cells(components));
  if (components.size() < 2) return {0.0, 0.0};
  if (components.back().centre - components.front().centre <= 1e-12 * std::sqrt(spread))
    return {scale * spread_of_means(components, scratch.weights), 0.0};

  std::vector<CellPair>& pairs = scratch.pairs;
  const double least_absolute =
      std::max(options.relative * within / scale, options.absolute / scale);
  const double pruned = list_pairs(components, spread, least_absolute, pairs);
  scratch.listed_pairs = pairs.size();
  double bound_sum = pruned;
  for (const CellPair& pair : pairs) bound_sum += pair.bound;
  if (options.bound_only) return {scale * bound_sum, 0.0};
  // The accuracy asked, absolute: relative to the whole integrand here (the within-cell part
  // plus the confusion, which is at least a quarter of the summed bounds of the pairs that
  // dominate), and never finer than the outer budget needs.
  const double absolute =
      std::max(options.relative * (within / scale + 0.25 * bound_sum), options.absolute / scale);
  // Drop the pairs whose bounds are below a quarter of the budget shared among all pairs.
  double error = pruned;
  drop_pairs_below(0.25 * absolute / static_cast<double>(pairs.size()), pairs, error);
  if (pairs.empty()) return {0.0, scale * error};
  // Of its share of the budget, each kept pair may leave 5% to the truncation of its range
  // and as much to the other cells when it is taken in closed form.
  const double pair_budget = 0.05 * absolute / static_cast<double>(pairs.size());
  const PairSpan span = fit_reaches(pairs, spread, pair_budget);
  error += pair_budget * static_cast<double>(pairs.size());
  // A pair that is not of neighbours has its integrand shaped by the cells between them, not a
  // single bump: then only the joint grid applies, and the closed forms are not needed.
  const std::size_t closed_forms =
      span.neighbours_only
          ? find_closed_forms(components, spread, pairs, pair_budget, scratch.closed_forms)
          : 0;

  TrapezoidOptions trapezoid;
  trapezoid.relative_tolerance = options.relative;
  // Two ways to the same integral; take the cheaper. Pair by pair, each bump costs ~40 nodes
  // of the sinh rule (or one closed form); all at once, the uniform rule needs steps of ~0.2
  // of the sharpest bump.
  const double pairwise_cost =
      40.0 * static_cast<double>(pairs.size() - closed_forms) + static_cast<double>(closed_forms);
  const double joint_cost = (span.to - span.from) / (0.2 * span.sharpest);
  if (!span.neighbours_only || joint_cost < pairwise_cost) {
    trapezoid.absolute_tolerance = 0.5 * absolute;
    const AdaptiveResult r = integrate_jointly(components, spread, span, trapezoid, scratch.grid);
    return {scale * r.value, scale * (error + r.error)};
  }
  trapezoid.absolute_tolerance = 0.5 * absolute / static_cast<double>(pairs.size());
  Sample total{0.0, error};
  integrate_pairwise(components, spread, pairs, scratch.closed_forms, trapezoid, scratch.exponents,
                     total);
  return {scale * total.value, scale * total.error};
}

}  // namespace modjscc::quadrature::detail
