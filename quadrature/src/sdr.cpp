#include "modjscc/quadrature/sdr.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <vector>

#include "cell_confusion.hpp"
#include "fixed_rule.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/core/normal.hpp"
#include "modjscc/quadrature/adaptive.hpp"
#include "modjscc/quadrature/gauss_rules.hpp"
#include "sdr_result.hpp"

// How the distortion is integrated
// --------------------------------
// Normalized source X ~ N(0,1), SI Y = X + Z (Z ~ N(0, s2)), channel B = c_k + beta X + N
// (N ~ N(0, sigma2)) on cell k. Rotate the observations into two independent statistics:
//   d = B - beta Y                      ~ N(c_k, V_d),          V_d = sigma2 + beta^2 s2,
//   e = (beta s2 B + sigma2 Y) / V_d    ~ N(X + kappa c_k, tau2), kappa = beta s2 / V_d,
// with tau2 = s2 sigma2 / V_d (docs/decoder-and-engine.md; S there is the Riccati solution). d depends on the cell only; given e and the cell, X is N(m_k, v)
// truncated to C_k, m_k = (e - kappa c_k)/(1 + tau2), v = tau2/(1 + tau2). So with
// a_k(e) = N(e - kappa c_k; 0, 1 + tau2) P_k(e) (P_k the mass of N(m_k, v) on C_k) and the
// truncated mean mu_k and variance V_k,
//   D = integral de H(e),
//   H(e) = sum_k a_k V_k  +  integral dd sum_k a_k N(d; c_k, V_d) (mu_k - mubar(d, e))^2,
// the law of total variance given (d, e): within-cell variance plus the spread of the cell means
// under the cell posterior. Both parts are sums of non-negative terms: no cancellation, even
// where D is 1e-7 of P_X. The truncated moments are exact (log-domain normal tails); only the
// two 1-D integrals are numerical, and the encoder's discontinuities enter only through the
// cell ends of those exact moments, so both integrands are smooth:
//  * outer (e): H is even (f is odd, the noises symmetric), so e runs over [0, inf) only, by
//    globally adaptive G10/K21 with breakpoints where some m_k crosses a cell end (where H
//    changes fast, on the scale sqrt(v)(1 + tau2)); panels evaluated in parallel, summed in
//    order. A first pass with every inner integral replaced by its upper bound gives the scale
//    of the absolute tolerances of the second.
//  * inner (d): a sum over pairs of cells, each a bump where their posteriors cross, with
//    rigorous bounds that drop the negligible ones (cell_confusion.cpp).
// Cells beyond |x| = 10.5 are left out (mass 1e-25); the reported error is the sum of all the
// quadrature error bounds.

namespace modjscc::quadrature {

std::string to_string(SdrStatus status) {
  switch (status) {
    case SdrStatus::converged:
      return "converged";
    case SdrStatus::max_panels:
      return "max_panels";
    case SdrStatus::tolerance_not_met:
      break;
  }
  return "tolerance_not_met";
}

namespace {

constexpr double source_support = 10.5;  // cells meeting [-10.5, 10.5] are integrated
constexpr double activity_width = 10.0;  // a cell is active while m_k is within 10 sd of it
constexpr double gaussian_reach = 12.0;  // ... and e - kappa c_k within 12 sd of 0
constexpr long max_cells = 20000;
// Cells whose posteriors overlap at one e: the inner integral's cost grows with their number
// (and the outer's breakpoints with it). 450 keeps one SDR within about a second at any SNR.
constexpr std::size_t max_active_cells = 450;
// The work of one SDR, in cells and pairs of cells met over all its evaluations: with a steep
// slope and weak SI, hundreds of cells alike to the channel meet at every e and each
// evaluation lists their pairs. About 3e7 of them take a CPU second, the budget (the SDRs of an
// optimizer's search meet 3e6 at most, at SNR 40 dB and P_X/P_Z 60 dB).
constexpr double max_work = 3e7;
constexpr double log_2pi = 1.83787706640934548356;

struct CellTerms {
  double offset;
  double lower, upper;
  double active_from, active_to;  // e-range where the cell's mass is not negligible
};

class DistortionIntegrand {
 public:
  DistortionIntegrand(const ModuloEncoder& encoder, double s2, double sigma2)
      : scratch_(static_cast<std::size_t>(omp_get_max_threads())) {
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
    require_few_active_cells(encoder, s2, sigma2);
  }

  /// Accuracy of each inner integral: relative to its own value, and absolute (in units of the
  /// outer integrand), so that negligible regions of e are not over-resolved.
  void set_inner_tolerance(double relative, double absolute) {
    inner_ = {relative, absolute, false};
  }

  /// Replace each inner integral by its upper bound (the sum of the pair bounds): the outer
  /// integral is then an upper bound of the distortion, cheap to compute.
  void set_bound_only() { inner_.bound_only = true; }

  /// Points in e where some m_k crosses a cell end, and the ends of the support; when `refined`,
  /// also the points that resolve each transition's tails.
  std::vector<double> breakpoints(bool refined) const {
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
    // Pieces of at most 2 sqrt(gain) over the e-range. Where the cells' offsets set their
    // active ranges far apart (|alpha - beta| large), pieces across the empty gaps between them
    // would grow without bound: then each range gets pieces of its own.
    if ((to - from) / (2.0 * std::sqrt(gain_)) <= 4096) {
      split_into_pieces(from, to, points);
    } else {
      for (const auto& [begin, end] : active_ranges()) split_into_pieces(begin, end, points);
    }
    std::sort(points.begin(), points.end());
    // Transitions closer than a few widths share one breakpoint. Fine partitions (strong SI)
    // switch many cells within a few widths of each other: a breakpoint each would force
    // hundreds of panels that the adaptive refinement does not need, so the distance grows with
    // the number of cells, from 4 widths (about 10 cells) to 20 (80 and more).
    const double width = sd_ * gain_;
    const double merge = std::clamp(0.25 * static_cast<double>(cells_.size()), 4.0, 20.0) * width;
    std::vector<double> kept;
    for (double p : points) {
      if (p < from || p > to) continue;
      if (kept.empty() || p - kept.back() > merge || p == to) kept.push_back(p);
    }
    if (kept.size() > 2 && kept[kept.size() - 1] - kept[kept.size() - 2] <= merge)
      kept.erase(kept.end() - 2);  // `to` was kept; drop the point just before it instead
    if (!refined) return kept;
    // A transition's erfc tails fall to 1e-3 at 3 widths and 1e-23 at 10: panels ending there
    // resolve them from the start (where the neighbouring transition is far enough away).
    const std::size_t transitions = kept.size();
    for (std::size_t i = 1; i + 1 < transitions; ++i)
      for (double offset : {3.0, 10.0}) {
        if (kept[i] - kept[i - 1] > (offset + 2) * width) kept.push_back(kept[i] - offset * width);
        if (kept[i + 1] - kept[i] > (offset + 2) * width) kept.push_back(kept[i] + offset * width);
      }
    std::sort(kept.begin(), kept.end());
    return kept;
  }

  /// The integrand at e: within-cell variance plus the spread of the cell means (an inner
  /// integral over d, with its error). Safe to call from the threads of one OpenMP team: each
  /// works in its own scratch space.
  Sample operator()(double e) const {
    Scratch& scratch = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
    std::vector<detail::CellComponent>& components = scratch.components;
    components.clear();
    double within = 0.0;
    for (const auto& cell : cells_) {
      if (e < cell.active_from || e > cell.active_to) continue;
      const double centred = e - kappa_ * cell.offset;
      const double m = centred / gain_;
      const auto t = normal::truncated_moments((cell.lower - m) / sd_, (cell.upper - m) / sd_);
      const double log_weight =
          -0.5 * (centred * centred / gain_ + std::log(gain_) + log_2pi) + t.log_mass;
      within += std::exp(log_weight) * variance_ * t.variance;
      components.push_back({cell.offset, log_weight, m + sd_ * t.mean});
    }
    if (over_budget()) return {0.0, 0.0};  // the result will be refused; finish fast
    const Sample between =
        detail::cell_confusion(components, spread_, within, inner_, scratch.confusion);
    work_.fetch_add(components.size() + scratch.confusion.listed_pairs, std::memory_order_relaxed);
    return {within + between.value, between.error};
  }

  /// True once the evaluations so far met more than max_work cells and pairs. The total is the
  /// same for any number of threads (the same evaluations run), so the verdict is too.
  bool over_budget() const {
    return static_cast<double>(work_.load(std::memory_order_relaxed)) > max_work;
  }

 private:
  // The e-ranges where some cell is active, in increasing order, overlapping ones merged.
  std::vector<std::pair<double, double>> active_ranges() const {
    std::vector<std::pair<double, double>> ranges;
    for (const auto& cell : cells_) ranges.emplace_back(cell.active_from, cell.active_to);
    std::sort(ranges.begin(), ranges.end());
    std::vector<std::pair<double, double>> merged;
    for (const auto& range : ranges) {
      if (!merged.empty() && range.first <= merged.back().second)
        merged.back().second = std::max(merged.back().second, range.second);
      else
        merged.push_back(range);
    }
    return merged;
  }

  // Interior points splitting [from, to] into equal pieces no wider than 2 sqrt(gain).
  void split_into_pieces(double from, double to, std::vector<double>& points) const {
    const double max_width = 2.0 * std::sqrt(gain_);
    const auto pieces = static_cast<long>(std::ceil((to - from) / max_width));
    for (long i = 1; i < pieces; ++i)
      points.push_back(from + (to - from) * static_cast<double>(i) / static_cast<double>(pieces));
  }

  // The most cells active at one e (a sweep over their ranges), refused beyond the limit.
  void require_few_active_cells(const ModuloEncoder& encoder, double s2, double sigma2) const {
    std::vector<std::pair<double, int>> events;
    for (const auto& cell : cells_) {
      events.emplace_back(cell.active_from, 1);
      events.emplace_back(cell.active_to, -1);
    }
    std::sort(events.begin(), events.end(), [](const auto& a, const auto& b) {
      return a.first < b.first || (a.first == b.first && a.second > b.second);
    });
    std::size_t active = 0, peak = 0;
    for (const auto& event : events) {
      active = static_cast<std::size_t>(static_cast<long>(active) + event.second);
      peak = std::max(peak, active);
    }
    if (peak > max_active_cells)
      throw outside_supported_range(
          "delta = " + format_number(encoder.delta()) + " leaves " + std::to_string(peak) +
          " cells in play at once at P_Z/P_X = " + format_number(s2) +
          " and SNR = " + format_number(1 / sigma2) + " (the engine integrates up to " +
          std::to_string(max_active_cells) +
          "): outside supported range; a wider delta or stronger SI is within it");
  }

  // The buffers of one thread, on cache lines of their own: a team of at most
  // omp_get_max_threads() threads (no num_threads clause) evaluates the integrand.
  struct alignas(64) Scratch {
    std::vector<detail::CellComponent> components;
    detail::ConfusionScratch confusion;
  };

  std::vector<CellTerms> cells_;
  double spread_, kappa_, gain_, variance_, sd_;
  detail::ConfusionOptions inner_;
  mutable std::vector<Scratch> scratch_;  // one per thread; no state, only capacity
  mutable std::atomic<std::size_t> work_{0};
};

}  // namespace

SdrResult sdr_modulo(const ModuloEncoder& encoder, const Setting& setting,
                     const SdrOptions& options) {
  detail::validate(options);
  const double s2 = setting.si_noise_ratio(), sigma2 = 1.0 / setting.snr();
  // The panel estimates (|K21 - G10| for Gauss-Kronrod, the squared halving difference for the
  // trapezoidal rules) are heuristics that can fall short of the true error by a small factor:
  // the engine aims `safety` times below the request and reports `safety` times its estimate.
  constexpr double safety = 2.0;
  const double target = options.relative_tolerance / safety;
  DistortionIntegrand integrand(encoder, s2, sigma2);
  // f is odd (t_{-k} = -t_k for both representatives) and the source, SI and channel noise are
  // symmetric, so (d, e) -> (-d, -e) leaves everything unchanged and H(-e) = H(e): integrate
  // over e >= 0 and double.
  auto positive_half = [&](bool refined) {
    std::vector<double> points{0.0};
    for (double point : integrand.breakpoints(refined))
      if (point > 0) points.push_back(point);
    return points;
  };
  // The tail refinements guard against errors of ~3e-9 that the panel estimates can miss:
  // needed only when that much accuracy is asked.
  const std::vector<double> breakpoints = positive_half(options.relative_tolerance < 1e-8);
  const double length = breakpoints.back() - breakpoints.front();
  AdaptiveOptions outer;
  outer.max_panels = options.max_panels;
  outer.parallel = options.parallel;
  // Pass 1: an upper bound of the distortion (inner integrals replaced by their bounds), by an
  // 8-point Gauss rule on each coarse panel; it only sets the absolute scale of the inner
  // tolerances, so a few percent is plenty.
  integrand.set_bound_only();
  double scale = 2 * detail::integrate_fixed(integrand, positive_half(false), options.parallel);
  // Pass 2: inner errors may add up to 0.3 of the target over the whole e-range. The bound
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

  if (integrand.over_budget())
    throw outside_supported_range(
        "the SDR of alpha = " + format_number(encoder.alpha()) +
        ", beta = " + format_number(encoder.beta()) +
        ", delta = " + format_number(encoder.delta()) + " at P_Z/P_X = " + format_number(s2) +
        " and SNR = " + format_number(1 / sigma2) + " needs more than " + format_number(max_work) +
        " cell and pair evaluations (many cells alike to the channel at once): outside "
        "supported range; a wider delta or stronger SI is within it");
  r.value *= 2;
  r.error *= 2 * safety;
  return detail::sdr_result(r, options.relative_tolerance);
}

}  // namespace modjscc::quadrature
