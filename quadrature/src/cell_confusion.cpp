#include "cell_confusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "modjscc/quadrature/logistic_normal.hpp"
#include "modjscc/quadrature/trapezoid.hpp"

// The integrand in d is sum_k p_k (mu_k - mubar)^2 = sum_{i<j} (mu_i - mu_j)^2 p_i p_j / p with
// p_k = a_k N(d; c_k, S) and p = sum_k p_k: exactly a sum over pairs of cells. Since
// p_i p_j / p <= sqrt(p_i p_j) / 2, pair (i, j) contributes at most
//   B_ij = (mu_i - mu_j)^2 sqrt(a_i a_j) exp(-gap^2/(8 S)) / 2,  spread as N(d; midpoint, S)
// (and less when another cell lies between them). Pairs whose bounds are negligible are
// dropped, their bounds joining the error. Each other pair is one bump where the two weights
// cross, of width ~ 2S/gap with exponential tails: integrated pair by pair with the
// sinh-trapezoidal rule, or, when many overlapping pairs count, all at once with the uniform
// trapezoidal rule, whose Gaussians follow a recurrence along the grid.

namespace modjscc::quadrature::detail {
namespace {

constexpr double negligible_log_ratio = 46.0;  // terms below e^-46 of the largest are skipped
constexpr double inv_sqrt_2pi = 0.39894228040143267794;
// On the joint grid a cell's Gaussian is followed until it falls below e^-60 of the heaviest
// cell (weights are relative to it): what is left is far below any tolerance asked.
constexpr double negligible_weight = 8.75651076269652e-27;

// A pair of cells, bounds on its contribution, and where its bump lies in d.
struct PairBound {
  std::size_t i, j;
  double bound;       // upper bound of its contribution
  double envelope;    // its integrand is below envelope * N(d; mid, S)
  double difference;  // mu_i - mu_j
  double mid, reach;  // it is integrated over mid +- reach
  double crossing;    // where the two posteriors cross
  double width;       // scale of the bump there
};

// Bounds on integral p_i p_j / p, in logs. Always p_i p_j / p <= sqrt(p_i p_j)/2 =
// sqrt(a_i a_j) exp(-gap^2/(8S)) N(d; mid, S) / 2: the Gaussian envelope. And p_i p_j / p_k for
// a cell k between them, which integrates to (a_i a_j / a_k) exp(-(c_k - c_i)(c_j - c_k)/S)
// (the pair's neighbours and the middle cell are the candidates worth trying).
struct LogBounds {
  double envelope, integral;
};

LogBounds log_pair_bounds(const std::vector<CellComponent>& c, std::size_t i, std::size_t j,
                          double spread) {
  const double gap = c[j].centre - c[i].centre;
  const double envelope =
      0.5 * (c[i].log_weight + c[j].log_weight) - gap * gap / (8.0 * spread) - M_LN2;
  double integral = envelope;
  for (std::size_t k : {i + 1, (i + j) / 2, j - 1}) {
    if (k <= i || k >= j) continue;
    integral =
        std::min(integral, c[i].log_weight + c[j].log_weight - c[k].log_weight -
                               (c[k].centre - c[i].centre) * (c[j].centre - c[k].centre) / spread);
  }
  return {envelope, integral};
}

// Neighbours far apart in d (g = gap/sqrt(S) >= 6) share their mass where every other cell is
// negligible. Their integral is then the two-cell closed form
//   integral p_i p_j / (p_i + p_j) dd = sqrt(a_i a_j) exp(-g^2/8) half_sech_mean(rho, g),
// rho = log(a_i/a_j), which the other cells lower by at most
//   sum_k integral p_k p_i p_j / (p_i + p_j)^2 <= sum_k integral p_k min(p_i/p_j, p_j/p_i),
// a Gaussian integral each: a_k (a_i/a_j) exp(-gap (c_k - c_j)/S) for a cell k above the pair,
// mirrored below. Returns the closed form and that bound, or nothing when g is too small.
struct SeparatedPair {
  bool applies = false;
  double value = 0, bound = 0;
};

SeparatedPair separated_pair(const std::vector<CellComponent>& c, std::size_t i, double spread,
                             double tiny) {
  const std::size_t j = i + 1, n = c.size();
  const double gap = c[j].centre - c[i].centre, g = gap / std::sqrt(spread);
  if (!(g >= 6.0)) return {};
  const double rho = c[i].log_weight - c[j].log_weight;
  SeparatedPair pair;
  pair.applies = true;
  pair.value =
      std::exp(0.5 * (c[i].log_weight + c[j].log_weight) - g * g / 8) * half_sech_mean(rho, g);
  // The terms fall with the distance to the pair (log weights <= 0): stop once even the
  // remaining cells at the current distance would add less than `tiny`, and count them so.
  auto side = [&](std::size_t k, double log_ratio, double distance, std::size_t remaining) {
    const double ceiling = std::exp(log_ratio - gap * distance / spread);
    if (ceiling * static_cast<double>(remaining) < tiny) {
      pair.bound += ceiling * static_cast<double>(remaining);
      return false;
    }
    pair.bound += std::exp(c[k].log_weight) * ceiling;
    return true;
  };
  for (std::size_t k = j + 1; k < n; ++k)
    if (!side(k, rho, c[k].centre - c[j].centre, n - k)) break;
  for (std::size_t k = i; k-- > 0;)
    if (!side(k, -rho, c[i].centre - c[k].centre, k + 1)) break;
  return pair;
}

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
                    double step, long nodes, double* values) {
  thread_local std::vector<double> mass, moment1, moment2, pivot;  // per node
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

}  // namespace

Sample cell_confusion(std::vector<CellComponent>& components, double spread, double within,
                      const ConfusionOptions& options) {
  if (components.size() < 2) return {0.0, 0.0};
  double log_max = -std::numeric_limits<double>::infinity();
  for (const auto& c : components) log_max = std::max(log_max, c.log_weight);
  components.erase(std::remove_if(components.begin(), components.end(),
                                  [&](const CellComponent& c) {
                                    return c.log_weight < log_max - negligible_log_ratio;
                                  }),
                   components.end());
  if (components.size() < 2) return {0.0, 0.0};
  std::sort(components.begin(), components.end(),
            [](const CellComponent& a, const CellComponent& b) { return a.centre < b.centre; });
  // Work relative to the largest weight (log weights <= 0); `scale` restores it.
  for (auto& c : components) c.log_weight -= log_max;
  const double scale = std::exp(log_max);
  const double sd = std::sqrt(spread);
  const std::size_t n = components.size();
  if (components.back().centre - components.front().centre <= 1e-12 * sd) {
    // d carries no information about the cell (alpha = beta): the spread is a plain sum.
    thread_local std::vector<double> weights;
    weights.clear();
    double mass = 0, first = 0;
    for (const auto& c : components) {
      weights.push_back(std::exp(c.log_weight));
      mass += weights.back();
      first += weights.back() * c.mean;
    }
    const double mean = first / mass;
    double sum = 0;
    for (std::size_t k = 0; k < n; ++k)
      sum += weights[k] * (components[k].mean - mean) * (components[k].mean - mean);
    return {scale * sum, 0.0};
  }

  // Pairs far apart in d are negligible, and there are n^2/2 of them: for each i, the walk over
  // j stops where a bound that falls with the gap (weights <= 1, |mu_i - mu_j| at most the
  // spread of all means) drops below a cut far under any drop threshold, and the pairs left
  // out join the bound with that value each.
  double lowest = components[0].mean, highest = lowest;
  for (const auto& c : components) {
    lowest = std::min(lowest, c.mean);
    highest = std::max(highest, c.mean);
  }
  const double log_max_squared = 2.0 * std::log(std::max(highest - lowest, 1e-300));
  const double least_absolute =
      std::max(options.relative * within / scale, options.absolute / scale);
  const double log_cut = std::log(1e-3 * least_absolute / static_cast<double>(n * n));
  thread_local std::vector<PairBound> pairs;
  pairs.clear();
  double pruned = 0;  // the bound of the pairs the walk left out
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double gap = components[j].centre - components[i].centre;
      const double log_reach =
          log_max_squared + 0.5 * components[i].log_weight - gap * gap / (8.0 * spread) - M_LN2;
      if (log_reach < log_cut) {
        pruned += static_cast<double>(n - j) * std::exp(log_reach);
        break;
      }
      const double difference = components[i].mean - components[j].mean;
      const LogBounds logs = log_pair_bounds(components, i, j, spread);
      const double squared = difference * difference;
      const double mid = 0.5 * (components[i].centre + components[j].centre);
      const double crossing =
          gap > 0 ? mid + spread * (components[i].log_weight - components[j].log_weight) / gap
                  : mid;
      const double width = gap > 0 ? std::min(2.0 * spread / gap, sd) : sd;
      pairs.push_back({i, j, squared * std::exp(logs.integral), squared * std::exp(logs.envelope),
                       difference, mid, 0.0, crossing, width});
    }
  }
  double bound_sum = pruned;
  for (const PairBound& pair : pairs) bound_sum += pair.bound;
  if (options.bound_only) return {scale * bound_sum, 0.0};
  // The accuracy asked, absolute: relative to the whole integrand here (the within-cell part
  // plus the confusion, which is at least a quarter of the summed bounds of the pairs that
  // dominate), and never finer than the outer budget needs.
  const double absolute =
      std::max(options.relative * (within / scale + 0.25 * bound_sum), options.absolute / scale);
  // Drop the pairs whose bounds are below a quarter of the budget shared among all pairs.
  const double drop_below = 0.25 * absolute / static_cast<double>(pairs.size());
  double error = pruned;
  std::size_t kept = 0;
  for (const PairBound& pair : pairs) {
    if (pair.bound <= drop_below)
      error += pair.bound;
    else
      pairs[kept++] = pair;
  }
  pairs.resize(kept);
  if (pairs.empty()) return {0.0, scale * error};
  // Each kept pair is integrated over mid +- reach, beyond which its Gaussian envelope leaves
  // at most `truncation`. A pair that is not of neighbours has its integrand shaped by the cells
  // between them, not a single bump: then all pairs are integrated at once.
  const double truncation = 0.05 * absolute / static_cast<double>(pairs.size());
  double from = std::numeric_limits<double>::infinity(), to = -from;
  double sharpest = sd;  // narrowest bump among the kept pairs
  bool neighbours_only = true;
  for (PairBound& pair : pairs) {
    pair.reach = (std::sqrt(2.0 * std::log(std::max(1.0, pair.envelope / truncation))) + 1.0) * sd;
    neighbours_only = neighbours_only && pair.j == pair.i + 1;
    pair.crossing = std::clamp(pair.crossing, pair.mid - pair.reach, pair.mid + pair.reach);
    from = std::min(from, pair.mid - pair.reach);
    to = std::max(to, pair.mid + pair.reach);
    sharpest = std::min(sharpest, pair.width);
  }
  error += truncation * static_cast<double>(pairs.size());

  // Well-separated neighbours have a closed form (separated_pair), when the other cells leave
  // it a small share of this pair's budget.
  thread_local std::vector<SeparatedPair> closed;
  closed.assign(pairs.size(), SeparatedPair{});
  std::size_t numeric = pairs.size();
  if (neighbours_only) {
    const double pair_budget = 0.05 * absolute / static_cast<double>(pairs.size());
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const double squared = pairs[p].difference * pairs[p].difference;
      SeparatedPair& c = closed[p];
      c = separated_pair(components, pairs[p].i, spread, 1e-3 * pair_budget / squared);
      if (c.applies && squared * c.bound <= pair_budget) {
        c.value *= squared;
        c.bound *= squared;
        --numeric;
      } else {
        c.applies = false;
      }
    }
  }

  TrapezoidOptions trapezoid;
  trapezoid.relative_tolerance = options.relative;
  // Two ways to the same integral; take the cheaper. Pair by pair, each bump costs ~40 nodes
  // of the sinh rule (or one closed form); all at once, the uniform rule needs steps of ~0.2
  // of the sharpest bump.
  const double pairwise_cost =
      40.0 * static_cast<double>(numeric) + static_cast<double>(pairs.size() - numeric);
  const double joint_cost = (to - from) / (0.2 * sharpest);
  if (!neighbours_only || joint_cost < pairwise_cost) {
    trapezoid.absolute_tolerance = 0.5 * absolute;
    auto grid = [&](double first, double step, long nodes, double* values) {
      spread_on_grid(components, spread, first, step, nodes, values);
    };
    const AdaptiveResult r = integrate_trapezoid(grid, from, to, 0.7 * sharpest, trapezoid);
    return {scale * r.value, scale * (error + r.error)};
  }
  thread_local std::vector<double> exponents;
  exponents.resize(n);
  NearbyWeights weights{components, 0.5 / spread, exponents};
  const double norm = inv_sqrt_2pi / sd;
  trapezoid.absolute_tolerance = 0.5 * absolute / static_cast<double>(pairs.size());
  double value = 0;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const PairBound& pair = pairs[p];
    if (closed[p].applies) {
      // The closed form overstates by at most the bound: take the middle.
      value += closed[p].value - 0.5 * closed[p].bound;
      error += 0.5 * closed[p].bound;
      continue;
    }
    // (mu_i - mu_j)^2 p_i p_j / p at d. The weights are at most 1 (log weights <= 0), so they
    // are exponentiated directly; below e^-700 everything is negligible.
    auto pair_term = [&](double d) {
      weights.at(d, pair.i, pair.j);
      const double q_i = exponents[pair.i], q_j = exponents[pair.j];
      if (q_i + q_j - 2 * weights.max < -2 * negligible_log_ratio || weights.max < -700) return 0.0;
      double mass = 0;
      for (std::size_t k = weights.first; k <= weights.last; ++k) {
        exponents[k] =
            exponents[k] > weights.max - negligible_log_ratio ? std::exp(exponents[k]) : 0;
        mass += exponents[k];
      }
      return norm * pair.difference * pair.difference * exponents[pair.i] * exponents[pair.j] /
             mass;
    };
    // A pair near the drop threshold needs few digits: start coarser.
    trapezoid.initial_level = pair.bound < 1e4 * trapezoid.absolute_tolerance ? -1 : 0;
    const AdaptiveResult r =
        integrate_sinh_trapezoid(pair_term, pair.crossing, pair.width, pair.mid - pair.reach,
                                 pair.mid + pair.reach, trapezoid);
    value += r.value;
    error += r.error;
  }
  return {scale * value, scale * error};
}

}  // namespace modjscc::quadrature::detail
