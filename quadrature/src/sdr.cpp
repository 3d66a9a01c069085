#include "modjscc/quadrature/sdr.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/normal.hpp"
#include "modjscc/quadrature/adaptive.hpp"
#include "modjscc/quadrature/trapezoid.hpp"

// How the distortion is integrated
// --------------------------------
// Normalized source X ~ N(0,1), SI Y = X + Z (Z ~ N(0, s2)), channel B = c_k + beta X + N
// (N ~ N(0, sigma2)) on cell k. Rotate the observations into two independent statistics:
//   d = B - beta Y                      ~ N(c_k, S),            S = sigma2 + beta^2 s2,
//   e = (beta s2 B + sigma2 Y) / S      ~ N(X + kappa c_k, tau2), kappa = beta s2 / S,
// with tau2 = s2 sigma2 / S. d depends on the cell only; given e and the cell, X is N(m_k, v)
// truncated to C_k, m_k = (e - kappa c_k)/(1 + tau2), v = tau2/(1 + tau2). So with
// a_k(e) = N(e - kappa c_k; 0, 1 + tau2) P_k(e) (P_k the mass of N(m_k, v) on C_k) and the
// truncated mean mu_k and variance V_k,
//   D = integral de [ sum_k a_k V_k  +  integral dd sum_k a_k N(d; c_k, S) (mu_k - mubar(d, e))^2 ],
// the law of total variance given (d, e): within-cell variance plus the spread of the cell means
// under the cell posterior. Both parts are sums of non-negative terms: no cancellation, even
// where D is 1e-7 of P_X. The truncated moments are exact (log-domain normal tails); only the
// two 1-D integrals are numerical:
//  * outer (e): globally adaptive G10/K21 with breakpoints where some m_k crosses a cell end
//    (the only places the integrand changes fast, on the scale sqrt(v)(1 + tau2)), panels no
//    wider than half the Gaussian scale; parallel over panels, summed in order.
//  * inner (d): for fixed e the cells are fixed Gaussian components in d; adaptive G10/K21
//    with breakpoints at the component centres and their pairwise crossovers, where the cell
//    posterior switches. Its error bound is carried into the outer sum.
// The integrand is smooth in (d, e); the encoder's discontinuities live only in the cell ends,
// which enter through the exact truncated moments. Cells beyond |x| = 10.5 are left out
// (mass 1e-25) and the remaining error is the sum of the quadrature error bounds.

namespace modjscc::quadrature {

std::string to_string(SdrStatus status) {
  return status == SdrStatus::converged ? "converged" : "max_panels";
}

namespace {

constexpr double source_support = 10.5;   // cells meeting [-10.5, 10.5] are integrated
constexpr double activity_width = 10.0;   // a cell is active while m_k is within 10 sd of it
constexpr double gaussian_reach = 12.0;   // ... and e - kappa c_k within 12 sd of 0
constexpr double negligible_log_ratio = 46.0;  // components below e^-46 of the largest dropped
constexpr long max_cells = 20000;
constexpr double log_2pi = 1.83787706640934548356;

struct CellTerms {
  double offset;
  double lower, upper;
  double active_from, active_to;  // e-range where the cell's mass is not negligible
};

// A pair of cells whose confusion is not negligible, and where its bump lies in d.
struct KeptPair {
  std::size_t i, j;
  double bound;       // upper bound of its contribution
  double difference;  // mu_i - mu_j
  double mid, reach;  // it is integrated over mid +- reach
  double crossing;    // where the two posteriors cross
  double width;       // scale of the bump there
};

struct Component {
  double centre;      // c_k: mean of d given the cell
  double log_weight;  // log a_k(e)
  double mean;        // mu_k(e)
};

class DistortionIntegrand {
 public:
  DistortionIntegrand(const ModuloEncoder& encoder, double s2, double sigma2) {
    const double beta = encoder.beta();
    spread_ = sigma2 + beta * beta * s2;
    const double tau2 = s2 * sigma2 / spread_;
    kappa_ = beta * s2 / spread_;
    gain_ = 1.0 + tau2;
    variance_ = tau2 / gain_;
    sd_ = std::sqrt(variance_);
    for (const Cell& cell : encoder.cells_covering(-source_support, source_support, max_cells)) {
      const double shift = kappa_ * cell.offset;
      // a_k(e) <= N(e - kappa c_k; 0, 1 + tau2): beyond 12 sd of that the cell is negligible too.
      const double reach = gaussian_reach * std::sqrt(gain_);
      const double from = std::max(gain_ * (cell.lower - activity_width * sd_), -reach) + shift;
      const double to = std::min(gain_ * (cell.upper + activity_width * sd_), reach) + shift;
      if (from < to) cells_.push_back({cell.offset, cell.lower, cell.upper, from, to});
    }
  }

  /// Accuracy of each inner integral: relative to its own value, and absolute (in units of the
  /// outer integrand), so that negligible regions of e are not over-resolved.
  void set_inner_tolerance(double relative, double absolute) {
    bound_only_ = false;
    inner_relative_ = relative;
    inner_absolute_ = absolute;
  }

  /// Replace each inner integral by its upper bound (the sum of the pair bounds): the outer
  /// integral is then an upper bound of the distortion, cheap to compute.
  void set_bound_only() { bound_only_ = true; }

  /// Points in e where some m_k crosses a cell end, and the ends of the support.
  std::vector<double> breakpoints() const {
    std::vector<double> points;
    double from = std::numeric_limits<double>::infinity(), to = -from;
    for (const auto& cell : cells_) {
      from = std::min(from, cell.active_from);
      to = std::max(to, cell.active_to);
      points.push_back(gain_ * cell.lower + kappa_ * cell.offset);
      points.push_back(gain_ * cell.upper + kappa_ * cell.offset);
    }
    points.push_back(from);
    points.push_back(to);
    const double max_width = 2.0 * std::sqrt(gain_);
    const auto pieces = static_cast<long>(std::ceil((to - from) / max_width));
    for (long i = 1; i < pieces; ++i)
      points.push_back(from + (to - from) * static_cast<double>(i) / static_cast<double>(pieces));
    std::sort(points.begin(), points.end());
    // Transitions closer than twice their width blur into one: one breakpoint serves them all.
    const double merge = 2.0 * sd_ * gain_;
    std::vector<double> kept;
    for (double p : points) {
      if (p < from || p > to) continue;
      if (kept.empty() || p - kept.back() > merge || p == to) kept.push_back(p);
    }
    if (kept.size() >= 2 && kept[kept.size() - 1] - kept[kept.size() - 2] <= merge &&
        kept.size() > 2)
      kept.erase(kept.end() - 2);
    return kept;
  }

  Sample operator()(double e) const {
    thread_local std::vector<Component> components;
    components.clear();
    double within = 0.0;
    for (const auto& cell : cells_) {
      if (e < cell.active_from || e > cell.active_to) continue;
      const double centred = e - kappa_ * cell.offset;
      const double m = centred / gain_;
      const auto t = normal::truncated_moments((cell.lower - m) / sd_, (cell.upper - m) / sd_);
      const double log_weight = -0.5 * (centred * centred / gain_ + std::log(gain_) + log_2pi) +
                                t.log_mass;
      within += std::exp(log_weight) * variance_ * t.variance;
      components.push_back({cell.offset, log_weight, m + sd_ * t.mean});
    }
    const Sample between = confusion(components, within);
    return {within + between.value, between.error};
  }

 private:
  // integral dd sum_k a_k N(d; c_k, S) (mu_k - mubar(d))^2 for the components at one e.
  Sample confusion(std::vector<Component>& components, double within) const {
    if (components.size() < 2) return {0.0, 0.0};
    double log_max = -std::numeric_limits<double>::infinity();
    for (const auto& c : components) log_max = std::max(log_max, c.log_weight);
    components.erase(std::remove_if(components.begin(), components.end(),
                                    [&](const Component& c) {
                                      return c.log_weight < log_max - negligible_log_ratio;
                                    }),
                     components.end());
    if (components.size() < 2) return {0.0, 0.0};
    std::sort(components.begin(), components.end(),
              [](const Component& a, const Component& b) { return a.centre < b.centre; });
    for (auto& c : components) c.log_weight -= log_max;
    const double scale = std::exp(log_max);
    const double sd_d = std::sqrt(spread_);
    const double lowest = components.front().centre, highest = components.back().centre;
    if (highest - lowest <= 1e-12 * sd_d) {
      // d carries no information about the cell (alpha = beta): the spread is a plain sum.
      double mass = 0, first = 0;
      for (const auto& c : components) {
        const double w = std::exp(c.log_weight);
        mass += w;
        first += w * c.mean;
      }
      const double mean = first / mass;
      double spread = 0;
      for (const auto& c : components)
        spread += std::exp(c.log_weight) * (c.mean - mean) * (c.mean - mean);
      return {scale * spread, 0.0};
    }
    // Exact pairwise form: sum_k p_k (mu_k - mubar)^2 = sum_{i<j} (mu_i - mu_j)^2 p_i p_j / p.
    // Since p_i p_j / p <= sqrt(p_i p_j) / 2, pair (i, j) contributes at most
    // B_ij = (mu_i - mu_j)^2 sqrt(a_i a_j) exp(-gap^2/(8 S)) / 2, spread as N(d; midpoint, S)
    // (tighter when another component lies between them). Pairs whose bound is negligible are
    // dropped (their bounds join the error). Each other pair is a single bump where the two
    // weights cross: integrated pair by pair with the sinh-trapezoidal rule, or, when many
    // overlapping pairs count, all at once with the uniform trapezoidal rule.
    const std::size_t n = components.size();
    const double inv_two_spread = 0.5 / spread_;
    const double norm = 1.0 / std::sqrt(2.0 * M_PI * spread_);
    thread_local std::vector<KeptPair> kept;
    kept.clear();
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        const Component &first = components[i], &second = components[j];
        const double gap = second.centre - first.centre;
        const double difference = first.mean - second.mean;
        // log of the bound on integral p_i p_j / p: sqrt(p_i p_j)/2 always, and p_i p_j / p_k for
        // any component k between them, which integrates to
        // (a_i a_j / a_k) exp(-(c_k - c_i)(c_j - c_k)/S).
        double log_bound = 0.5 * (first.log_weight + second.log_weight) -
                           gap * gap / (8.0 * spread_) - M_LN2;
        // (the neighbours of the pair and the middle one are the candidates worth trying)
        for (std::size_t k : {i + 1, (i + j) / 2, j - 1}) {
          if (k <= i || k >= j) continue;
          log_bound = std::min(log_bound, first.log_weight + second.log_weight -
                                              components[k].log_weight -
                                              (components[k].centre - first.centre) *
                                                  (second.centre - components[k].centre) / spread_);
        }
        const double bound = difference * difference * std::exp(log_bound);
        const double mid = 0.5 * (first.centre + second.centre);
        const double crossing =
            gap > 0 ? mid + spread_ * (first.log_weight - second.log_weight) / gap : mid;
        const double width = gap > 0 ? std::min(2.0 * spread_ / gap, sd_d) : sd_d;
        kept.push_back({i, j, bound, difference, mid, 0.0, crossing, width});
      }
    }
    // The accuracy asked of this inner integral, absolute: relative to the whole integrand here
    // (within-cell part plus the confusion, which is at least a quarter of the summed bounds for
    // the pairs that dominate), and never finer than the outer budget needs.
    double bound_sum = 0;
    for (const KeptPair& pair : kept) bound_sum += pair.bound;
    const double absolute =
        std::max(inner_relative_ * (within / scale + 0.25 * bound_sum), inner_absolute_ / scale);
    // Drop the pairs whose bounds are below a quarter of the budget shared among all pairs.
    const double drop_below = 0.25 * absolute / static_cast<double>(kept.size());
    double dropped = 0;
    std::size_t count = 0;
    for (const KeptPair& pair : kept) {
      if (bound_only_ || pair.bound <= drop_below)
        dropped += pair.bound;
      else
        kept[count++] = pair;
    }
    kept.resize(count);
    // Each kept pair is integrated over mid +- reach, beyond which its Gaussian bound leaves at
    // most `truncation`.
    const double truncation = 0.05 * absolute / static_cast<double>(std::max<std::size_t>(1, kept.size()));
    double from = std::numeric_limits<double>::infinity(), to = -from;
    double sharpest = sd_d;  // narrowest bump width among kept pairs
    for (KeptPair& pair : kept) {
      pair.reach = (std::sqrt(2.0 * std::log(std::max(1.0, pair.bound / truncation))) + 1.0) * sd_d;
      pair.crossing = std::clamp(pair.crossing, pair.mid - pair.reach, pair.mid + pair.reach);
      from = std::min(from, pair.mid - pair.reach);
      to = std::max(to, pair.mid + pair.reach);
      sharpest = std::min(sharpest, pair.width);
    }
    if (bound_only_) return {scale * dropped, 0.0};
    if (kept.empty()) return {0.0, scale * dropped};
    // Log weights at d relative to their maximum q_max; components far below it are skipped.
    // Components are sorted by centre and their log weights are <= 0, so walking outwards from
    // [from_index, to_index], the first one below q_max - 46 on Gaussian distance alone ends it.
    thread_local std::vector<double> exponents;
    exponents.resize(n);
    auto weigh = [&](double d, std::size_t low, std::size_t high, std::size_t& first_used,
                     std::size_t& last_used) {
      auto exponent = [&](std::size_t k) {
        const double offset = d - components[k].centre;
        return components[k].log_weight - offset * offset * inv_two_spread;
      };
      double q_max = -std::numeric_limits<double>::infinity();
      for (std::size_t k = low; k <= high; ++k) q_max = std::max(q_max, exponents[k] = exponent(k));
      while (low > 0) {
        const double offset = d - components[low - 1].centre;
        if (-offset * offset * inv_two_spread < q_max - negligible_log_ratio) break;
        --low;
        q_max = std::max(q_max, exponents[low] = exponent(low));
      }
      while (high + 1 < n) {
        const double offset = d - components[high + 1].centre;
        if (-offset * offset * inv_two_spread < q_max - negligible_log_ratio) break;
        ++high;
        q_max = std::max(q_max, exponents[high] = exponent(high));
      }
      first_used = low;
      last_used = high;
      return q_max;
    };
    // Two ways to the same integral; take the cheaper. Pair by pair, each bump costs ~40 nodes
    // of the sinh rule; all at once, the uniform rule needs steps of ~0.2 of the sharpest bump.
    const double pairwise_cost = 40.0 * static_cast<double>(kept.size());
    const double joint_cost = (to - from) / (0.2 * sharpest);
    TrapezoidOptions options;
    options.relative_tolerance = inner_relative_;
    double value = 0, error = dropped;
    if (joint_cost < pairwise_cost) {
      // sum_k p_k (mu_k - mubar)^2 on a uniform grid of d. Each component's Gaussian follows a
      // two-multiplication recurrence outwards from its centre (no exp per node), and the
      // spread is accumulated about the mean of the nearest component (no cancellation).
      auto spread_on_grid = [&](double first, double step, long nodes, double* values) {
        thread_local std::vector<double> mass, moment1, moment2, pivot;  // per node
        for (auto* v : {&mass, &moment1, &moment2, &pivot}) v->assign(static_cast<std::size_t>(nodes), 0.0);
        std::size_t nearest = 0;
        for (long m = 0; m < nodes; ++m) {
          const double d = first + static_cast<double>(m) * step;
          while (nearest + 1 < n && std::abs(components[nearest + 1].centre - d) <
                                        std::abs(components[nearest].centre - d))
            ++nearest;
          pivot[m] = components[nearest].mean;
        }
        const double decay = std::exp(-step * step / spread_);
        for (const Component& c : components) {
          const long start = std::clamp(static_cast<long>(std::lround((c.centre - first) / step)),
                                        0L, nodes - 1);
          const double offset = first + static_cast<double>(start) * step - c.centre;
          const double peak = std::exp(c.log_weight - offset * offset * inv_two_spread);
          auto accumulate = [&](long m, double weight) {
            const double deviation = c.mean - pivot[m];
            mass[m] += weight;
            moment1[m] += weight * deviation;
            moment2[m] += weight * deviation * deviation;
          };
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
            for (; m >= 0 && m < nodes && weight > 1e-300; m += direction) {
              accumulate(m, weight);
              weight *= ratio;
              ratio *= decay;
            }
          }
        }
        for (long m = 0; m < nodes; ++m)
          values[m] = mass[m] > 0
                          ? norm * std::max(0.0, moment2[m] - moment1[m] * moment1[m] / mass[m])
                          : 0.0;
      };
      options.absolute_tolerance = 0.5 * absolute;
      const AdaptiveResult r = integrate_trapezoid(spread_on_grid, from, to, 0.7 * sharpest, options);
      value = r.value;
      error += r.error + truncation * static_cast<double>(kept.size());
    } else {
      options.absolute_tolerance = 0.5 * absolute / static_cast<double>(kept.size());
      for (const KeptPair& pair : kept) {
        // (mu_i - mu_j)^2 p_i p_j / p at d.
        auto pair_term = [&](double d) {
          std::size_t low = 0, high = 0;
          const double q_max = weigh(d, pair.i, pair.j, low, high);
          // Weights are at most 1 here (log weights <= 0), so they are exponentiated directly;
          // below e^-700 everything is negligible.
          const double q_i = exponents[pair.i], q_j = exponents[pair.j];
          if (q_i + q_j - 2 * q_max < -2 * negligible_log_ratio || q_max < -700) return 0.0;
          double mass = 0;
          for (std::size_t k = low; k <= high; ++k)
            if (exponents[k] > q_max - negligible_log_ratio) mass += exponents[k] = std::exp(exponents[k]);
            else exponents[k] = 0;
          return norm * pair.difference * pair.difference * exponents[pair.i] * exponents[pair.j] /
                 mass;
        };
        // A pair near the drop threshold needs few digits: start coarser.
        options.initial_level = pair.bound < 1e4 * options.absolute_tolerance ? -1 : 0;
        const AdaptiveResult r = integrate_sinh_trapezoid(
            pair_term, pair.crossing, pair.width, pair.mid - pair.reach, pair.mid + pair.reach,
            options);
        value += r.value;
        error += r.error + truncation;
      }
    }
    return {scale * value, scale * error};
  }

  std::vector<CellTerms> cells_;
  double spread_, kappa_, gain_, variance_, sd_;
  double inner_relative_ = 1e-3, inner_absolute_ = 0.0;
  bool bound_only_ = false;
};

}  // namespace

SdrResult sdr_modulo(const ModuloEncoder& encoder, const Setting& setting,
                     const SdrOptions& options) {
  require_open_interval("relative_tolerance", options.relative_tolerance, 1e-14, 1.0);
  if (options.max_panels < 1) throw invalid_parameter("max_panels", options.max_panels, "[1, inf)");
  const double s2 = setting.si_noise_ratio(), sigma2 = 1.0 / setting.snr();
  const double target = options.relative_tolerance;
  DistortionIntegrand integrand(encoder, s2, sigma2);
  // f is odd (t_{-k} = -t_k for both representatives) and the source, SI and channel noise are
  // symmetric, so (d, e) -> (-d, -e) leaves everything unchanged and H(-e) = H(e): integrate
  // over e >= 0 and double.
  std::vector<double> breakpoints{0.0};
  for (double point : integrand.breakpoints())
    if (point > 0) breakpoints.push_back(point);
  const double length = breakpoints.back() - breakpoints.front();
  AdaptiveOptions outer;
  outer.max_panels = options.max_panels;
  outer.parallel = options.parallel;
  // Pass 1: an upper bound of the distortion (inner integrals replaced by their bounds), to 1e-2;
  // it sets the absolute scale of the inner tolerances.
  outer.relative_tolerance = 1e-2;
  integrand.set_bound_only();
  double scale = 2 * integrate_adaptive(integrand, breakpoints, outer).value;
  // Pass 2: inner errors may add up to a tenth of the target over the whole e-range. The bound
  // may overstate the distortion; if that leaves the inner errors too large, pass 2 runs again
  // on the scale it found.
  outer.relative_tolerance = 0.9 * target;
  AdaptiveResult r;
  for (int attempt = 0; attempt < 2; ++attempt) {
    integrand.set_inner_tolerance(0.3 * target, 0.3 * target * 0.5 * scale / length);
    r = integrate_adaptive(integrand, breakpoints, outer);
    if (r.converged || scale <= 4 * r.value) break;
    scale = 2 * r.value;
  }

  r.value *= 2;
  r.error *= 2;
  SdrResult result;
  result.distortion = r.value;
  result.sdr = 1.0 / r.value;
  result.relative_error_estimate = r.error / r.value;
  result.error_estimate = result.sdr * result.relative_error_estimate;
  result.evaluations = r.evaluations;
  result.panels = r.panels;
  result.status = r.converged ? SdrStatus::converged : SdrStatus::max_panels;
  return result;
}

}  // namespace modjscc::quadrature
