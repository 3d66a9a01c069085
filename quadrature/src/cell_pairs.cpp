#include "cell_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "modjscc/quadrature/logistic_normal.hpp"

// Pair (i, j) contributes (mu_i - mu_j)^2 integral p_i p_j / p dd, p_k = a_k N(d; c_k, S),
// p = sum_k p_k. Since p_i p_j / p <= sqrt(p_i p_j) / 2, that is at most
//   B_ij = (mu_i - mu_j)^2 sqrt(a_i a_j) exp(-gap^2/(8 S)) / 2,  spread as N(d; midpoint, S)
// (and less when another cell lies between them): the bounds that decide which pairs count.

namespace modjscc::quadrature::detail {
namespace {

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

// Pair (i, j) with its bounds, and the place and width of its bump: where the two weights
// cross, of width ~ 2S/gap (never wider than the Gaussians themselves).
CellPair bounded_pair(const std::vector<CellComponent>& c, std::size_t i, std::size_t j,
                      double spread) {
  const double sd = std::sqrt(spread);
  const double gap = c[j].centre - c[i].centre;
  const LogBounds logs = log_pair_bounds(c, i, j, spread);
  CellPair pair{};
  pair.i = i;
  pair.j = j;
  pair.difference = c[i].mean - c[j].mean;
  const double squared = pair.difference * pair.difference;
  pair.bound = squared * std::exp(logs.integral);
  pair.envelope = squared * std::exp(logs.envelope);
  pair.mid = 0.5 * (c[i].centre + c[j].centre);
  pair.reach = 0.0;  // set by fit_reaches, once the tolerance is known
  pair.crossing =
      gap > 0 ? pair.mid + spread * (c[i].log_weight - c[j].log_weight) / gap : pair.mid;
  pair.width = gap > 0 ? std::min(2.0 * spread / gap, sd) : sd;
  return pair;
}

}  // namespace

// Pairs far apart in d are negligible, and there are n^2/2 of them: for each i, the walk over
// j stops where a bound that falls with the gap (weights <= 1, |mu_i - mu_j| at most the
// spread of all means) drops below a cut far under any drop threshold, and the pairs left
// out join the bound with that value each.
double list_pairs(const std::vector<CellComponent>& cells, double spread, double least_absolute,
                  std::vector<CellPair>& pairs) {
  const std::size_t n = cells.size();
  double lowest = cells[0].mean, highest = lowest;
  for (const auto& c : cells) {
    lowest = std::min(lowest, c.mean);
    highest = std::max(highest, c.mean);
  }
  const double log_max_squared = 2.0 * std::log(std::max(highest - lowest, 1e-300));
  const double log_cut = std::log(1e-3 * least_absolute / static_cast<double>(n * n));
  pairs.clear();
  double pruned = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double gap = cells[j].centre - cells[i].centre;
      const double log_reach =
          log_max_squared + 0.5 * cells[i].log_weight - gap * gap / (8.0 * spread) - M_LN2;
      if (log_reach < log_cut) {
        pruned += static_cast<double>(n - j) * std::exp(log_reach);
        break;
      }
      pairs.push_back(bounded_pair(cells, i, j, spread));
    }
  }
  return pruned;
}

void drop_pairs_below(double threshold, std::vector<CellPair>& pairs, double& error) {
  std::size_t kept = 0;
  for (const CellPair& pair : pairs) {
    if (pair.bound <= threshold)
      error += pair.bound;
    else
      pairs[kept++] = pair;
  }
  pairs.resize(kept);
}

// A pair's envelope is Gaussian with sd sqrt(S): beyond sqrt(2 log(envelope/truncation)) sd of
// its midpoint it leaves less than `truncation`; one more sd is a margin for the bump's tails.
PairSpan fit_reaches(std::vector<CellPair>& pairs, double spread, double truncation) {
  const double sd = std::sqrt(spread);
  PairSpan span{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                sd, true};
  for (CellPair& pair : pairs) {
    pair.reach = (std::sqrt(2.0 * std::log(std::max(1.0, pair.envelope / truncation))) + 1.0) * sd;
    span.neighbours_only = span.neighbours_only && pair.j == pair.i + 1;
    pair.crossing = std::clamp(pair.crossing, pair.mid - pair.reach, pair.mid + pair.reach);
    span.from = std::min(span.from, pair.mid - pair.reach);
    span.to = std::max(span.to, pair.mid + pair.reach);
    span.sharpest = std::min(span.sharpest, pair.width);
  }
  return span;
}

// Neighbours far apart in d (g = gap/sqrt(S) >= 6) share their mass where every other cell is
// negligible. Their integral is then the two-cell closed form
//   integral p_i p_j / (p_i + p_j) dd = sqrt(a_i a_j) exp(-g^2/8) half_sech_mean(rho, g),
// rho = log(a_i/a_j), which the other cells lower by at most
//   sum_k integral p_k p_i p_j / (p_i + p_j)^2 <= sum_k integral p_k min(p_i/p_j, p_j/p_i),
// a Gaussian integral each: a_k (a_i/a_j) exp(-gap (c_k - c_j)/S) for a cell k above the pair,
// mirrored below.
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

std::size_t find_closed_forms(const std::vector<CellComponent>& cells, double spread,
                              const std::vector<CellPair>& pairs, double pair_budget,
                              std::vector<SeparatedPair>& closed) {
  closed.assign(pairs.size(), SeparatedPair{});
  std::size_t applying = 0;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const double squared = pairs[p].difference * pairs[p].difference;
    SeparatedPair& c = closed[p];
    c = separated_pair(cells, pairs[p].i, spread, 1e-3 * pair_budget / squared);
    if (c.applies && squared * c.bound <= pair_budget) {
      c.value *= squared;
      c.bound *= squared;
      ++applying;
    } else {
      c.applies = false;
    }
  }
  return applying;
}

}  // namespace modjscc::quadrature::detail
