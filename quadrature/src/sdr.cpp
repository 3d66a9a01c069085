#include "modjscc/quadrature/sdr.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/normal.hpp"
#include "modjscc/quadrature/adaptive.hpp"
#include "modjscc/quadrature/sinh_trapezoid.hpp"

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
constexpr double negligible_log_ratio = 46.0;  // components below e^-46 of the largest dropped
constexpr long max_cells = 20000;
constexpr double log_2pi = 1.83787706640934548356;

struct CellTerms {
  double offset;
  double lower, upper;
  double active_from, active_to;  // e-range where the cell's mass is not negligible
};

struct Pair {
  std::size_t i, j;
  double weight;  // (mu_i - mu_j)^2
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
      cells_.push_back({cell.offset, cell.lower, cell.upper,
                        gain_ * (cell.lower - activity_width * sd_) + shift,
                        gain_ * (cell.upper + activity_width * sd_) + shift});
    }
  }

  /// Accuracy of each inner integral: relative to its own value, and absolute (in units of the
  /// outer integrand), so that negligible regions of e are not over-resolved.
  void set_inner_tolerance(double relative, double absolute) {
    inner_relative_ = relative;
    inner_absolute_ = absolute;
  }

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
    // Transitions closer than half their width blur into one: one breakpoint serves them all.
    const double merge = 0.5 * sd_ * gain_;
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
    // dropped (their bounds join the error); each other pair is a single bump where the two
    // weights cross, integrated by the sinh-trapezoidal rule.
    const double absolute = std::max(inner_relative_ * within, inner_absolute_) / scale;
    const std::size_t n = components.size();
    const double drop_each = 0.1 * absolute / static_cast<double>(n * (n - 1) / 2);
    const double inv_two_spread = 0.5 / spread_;
    const double norm = 1.0 / std::sqrt(2.0 * M_PI * spread_);
    thread_local std::vector<double> exponents;
    exponents.resize(n);
    double value = 0, error = 0;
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
        for (std::size_t k = i + 1; k < j; ++k)
          log_bound = std::min(log_bound, first.log_weight + second.log_weight -
                                              components[k].log_weight -
                                              (components[k].centre - first.centre) *
                                                  (second.centre - components[k].centre) / spread_);
        const double bound = difference * difference * std::exp(log_bound);
        if (!(bound > drop_each)) {
          error += bound;
          continue;
        }
        // (mu_i - mu_j)^2 p_i p_j / p at d, all in the log domain relative to the largest term.
        auto pair_term = [&](double d) {
          auto exponent = [&](std::size_t k) {
            const double offset = d - components[k].centre;
            return components[k].log_weight - offset * offset * inv_two_spread;
          };
          // Components are sorted by centre and their log weights are <= 0: walking outwards
          // from the pair, the first one below q_max - 46 on Gaussian distance alone ends the walk.
          double q_max = -std::numeric_limits<double>::infinity();
          for (std::size_t k = i; k <= j; ++k) q_max = std::max(q_max, exponents[k] = exponent(k));
          std::size_t low = i, high = j;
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
          const double q_pair = exponents[i] + exponents[j] - 2 * q_max;
          if (q_pair < -2 * negligible_log_ratio) return 0.0;
          double mass = 0;
          for (std::size_t k = low; k <= high; ++k) {
            const double q = exponents[k] - q_max;
            if (q > -negligible_log_ratio) mass += std::exp(q);
          }
          return norm * difference * difference * std::exp(q_pair + q_max) / mass;
        };
        const double mid = 0.5 * (first.centre + second.centre);
        const double reach = (std::sqrt(2.0 * std::log(bound / drop_each)) + 1.0) * sd_d;
        const double crossing =
            gap > 0 ? mid + spread_ * (first.log_weight - second.log_weight) / gap : mid;
        const double centre = std::clamp(crossing, mid - reach, mid + reach);
        const double width = gap > 0 ? std::min(2.0 * spread_ / gap, sd_d) : sd_d;
        SinhTrapezoidOptions options;
        options.relative_tolerance = inner_relative_;
        options.absolute_tolerance = 0.5 * absolute / static_cast<double>(n);
        // A pair near the drop threshold needs few digits: start coarser.
        if (bound < 1e4 * options.absolute_tolerance) options.initial_level = -1;
        const AdaptiveResult r =
            integrate_sinh_trapezoid(pair_term, centre, width, mid - reach, mid + reach, options);
        // Beyond mid +- reach the pair has at most drop_each left.
        value += r.value;
        error += r.error + drop_each;
      }
    }
    return {scale * value, scale * error};
  }

  std::vector<CellTerms> cells_;
  double spread_, kappa_, gain_, variance_, sd_;
  double inner_relative_ = 1e-3, inner_absolute_ = 0.0;
};

}  // namespace

SdrResult sdr_modulo(const ModuloEncoder& encoder, const Setting& setting,
                     const SdrOptions& options) {
  require_open_interval("relative_tolerance", options.relative_tolerance, 1e-14, 1.0);
  if (options.max_panels < 1) throw invalid_parameter("max_panels", options.max_panels, "[1, inf)");
  const double s2 = setting.si_noise_ratio(), sigma2 = 1.0 / setting.snr();
  // The quadrature's own error bounds are pessimistic (|K21 - G10|); aim a little below the
  // request so the reported bound meets it.
  const double target = options.relative_tolerance;
  DistortionIntegrand integrand(encoder, s2, sigma2);
  const std::vector<double> breakpoints = integrand.breakpoints();
  AdaptiveOptions outer;
  outer.max_panels = options.max_panels;
  outer.parallel = options.parallel;
  // Pass 1: the distortion to 1e-2, which sets the absolute scale of pass 2's tolerances.
  outer.relative_tolerance = 1e-2;
  integrand.set_inner_tolerance(1e-3, 0.0);
  const double rough = integrate_adaptive(integrand, breakpoints, outer).value;
  // Pass 2: inner errors may add up to a tenth of the target over the whole e-range.
  const double length = breakpoints.back() - breakpoints.front();
  integrand.set_inner_tolerance(0.1 * target, 0.1 * target * rough / length);
  outer.relative_tolerance = 0.9 * target;
  const AdaptiveResult r = integrate_adaptive(integrand, breakpoints, outer);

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
