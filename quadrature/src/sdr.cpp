#include "modjscc/quadrature/sdr.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/normal.hpp"
#include "modjscc/quadrature/adaptive.hpp"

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

struct Component {
  double centre;      // c_k: mean of d given the cell
  double log_weight;  // log a_k(e)
  double mean;        // mu_k(e)
};

class DistortionIntegrand {
 public:
  DistortionIntegrand(const ModuloEncoder& encoder, double s2, double sigma2, double tolerance)
      : inner_tolerance_(tolerance) {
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
    const double max_width = 0.5 * std::sqrt(gain_);
    const auto pieces = static_cast<long>(std::ceil((to - from) / max_width));
    for (long i = 1; i < pieces; ++i)
      points.push_back(from + (to - from) * static_cast<double>(i) / static_cast<double>(pieces));
    std::sort(points.begin(), points.end());
    points.erase(std::remove_if(points.begin(), points.end(),
                                [&](double p) { return p < from || p > to; }),
                 points.end());
    return points;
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
    const double inv_two_spread = 0.5 / spread_;
    const double norm = 1.0 / std::sqrt(2.0 * M_PI * spread_);
    auto integrand = [&](double d) -> Sample {
      double q_max = -std::numeric_limits<double>::infinity();
      for (const auto& c : components)
        q_max = std::max(q_max, c.log_weight - (d - c.centre) * (d - c.centre) * inv_two_spread);
      double mass = 0, first = 0;
      thread_local std::vector<double> weights;
      weights.resize(components.size());
      for (std::size_t i = 0; i < components.size(); ++i) {
        const auto& c = components[i];
        weights[i] = std::exp(c.log_weight - (d - c.centre) * (d - c.centre) * inv_two_spread - q_max);
        mass += weights[i];
        first += weights[i] * c.mean;
      }
      const double mean = first / mass;
      double spread = 0;
      for (std::size_t i = 0; i < components.size(); ++i) {
        const double deviation = components[i].mean - mean;
        spread += weights[i] * deviation * deviation;
      }
      return {norm * std::exp(q_max) * spread, 0.0};
    };
    std::vector<double> points{lowest - activity_width * sd_d, highest + activity_width * sd_d};
    for (std::size_t i = 0; i < components.size(); ++i) {
      points.push_back(components[i].centre);
      if (i + 1 < components.size()) {
        const auto &a = components[i], &b = components[i + 1];
        const double gap = b.centre - a.centre;
        if (gap > 0) {
          const double crossing = 0.5 * (a.centre + b.centre) + spread_ * (a.log_weight - b.log_weight) / gap;
          if (crossing > points[0] && crossing < points[1]) points.push_back(crossing);
        }
      }
    }
    AdaptiveOptions options;
    options.relative_tolerance = inner_tolerance_;
    options.absolute_tolerance = inner_tolerance_ * within / scale;
    options.max_panels = 2000;
    const AdaptiveResult r = integrate_adaptive(integrand, points, options);
    return {scale * r.value, scale * r.error};
  }

  std::vector<CellTerms> cells_;
  double spread_, kappa_, gain_, variance_, sd_;
  double inner_tolerance_;
};

}  // namespace

SdrResult sdr_modulo(const ModuloEncoder& encoder, const Setting& setting,
                     const SdrOptions& options) {
  require_open_interval("relative_tolerance", options.relative_tolerance, 1e-14, 1.0);
  if (options.max_panels < 1) throw invalid_parameter("max_panels", options.max_panels, "[1, inf)");
  const double s2 = setting.si_noise_ratio(), sigma2 = 1.0 / setting.snr();
  // The quadrature's own error bounds are pessimistic (|K21 - G10|); aim a little below the
  // request so the reported bound meets it.
  const double target = 0.5 * options.relative_tolerance;
  const DistortionIntegrand integrand(encoder, s2, sigma2, 0.1 * target);
  AdaptiveOptions outer;
  outer.relative_tolerance = 0.9 * target;
  outer.max_panels = options.max_panels;
  outer.parallel = options.parallel;
  const AdaptiveResult r = integrate_adaptive(integrand, integrand.breakpoints(), outer);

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
