#include "modjscc/quadrature/piecewise_sdr.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

#include "fixed_rule.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/quadrature/adaptive.hpp"
#include "piece_mixture.hpp"
#include "sdr_result.hpp"

// How the distortion is integrated
// --------------------------------
// Normalized source X ~ N(0,1), SI Y = X + Z (Z ~ N(0, s2)), channel B = f(X) + N (N ~ N(0,
// sigma2)). Given y, X is N(mu_y, v_y) a priori (mu_y = y/(1 + s2), v_y = s2/(1 + s2)); given
// (b, y), the posterior is a mixture of one truncated Gaussian per piece (piece_mixture.hpp), so
// h(b, y) = p(b, y) Var[X | b, y] is exact and non-negative (the law of total variance, summed
// about the heaviest component: no cancellation). D is its integral over b (inner) and y
// (outer), both globally adaptive G10/K21:
//  * inner (b, y fixed): the pieces within 8 sd of mu_y (the others carry e^-32 of the mass)
//    map their x-ranges onto b-ranges c_j + s_j x, widened by 12 channel sd; breakpoints at
//    those ends, at the images of the piece ends (where the posterior switches pieces), at the
//    image of mu_y, and panels no wider than six predictive sd.
//  * outer (y): over 12 sd of Y ~ N(0, 1 + s2), with breakpoints where mu_y crosses a piece
//    end and panels no wider than three sd of Y, evaluated in parallel and summed in order.
// Denser breakpoints (3 and 10 transition widths either side of each switch, as sdr_modulo
// places them) changed no result beyond 1e-12 in the tests and cost twice the time. A rough
// pass (a fixed rule, loose inner integrals) finds the scale of D for the inner integrals'
// absolute tolerances. An odd map (f(-x) = -f(x): mirrored pieces) gives h(-b, -y) = h(b, y),
// and then y >= 0 is integrated and doubled.

namespace modjscc::quadrature {
namespace {

constexpr double piece_reach = 8.0;     // pieces within 8 sd of mu_y enter the posterior
constexpr double channel_reach = 12.0;  // b within 12 channel sd of a piece's image
constexpr double source_reach = 12.0;   // y within 12 sd of 0
constexpr int inner_max_panels = 4000;
constexpr double min_gap_channel_sd = 1.0;  // inner breakpoints at least this far apart
// Component evaluations of one SDR: about 1e7 take a CPU second.
constexpr double max_work = 1e8;
constexpr double log_2pi = 1.83787706640934548356;

class PiecewiseDistortion {
 public:
  PiecewiseDistortion(const PiecewiseAffineEncoder& encoder, double s2, double sigma2)
      : pieces_(encoder.pieces()),
        s2_(s2),
        sigma2_(sigma2),
        v_y_(s2 / (1 + s2)),
        sd_y_(std::sqrt(s2 / (1 + s2))),
        odd_(encoder.is_odd()) {
    detail::piece_lines(pieces_, {0.0, v_y_, 1.0, sigma2_, 0.0}, lines_);
  }

  /// Whether only y >= 0 is integrated (and doubled).
  bool odd() const { return odd_; }

  void set_inner_tolerance(double relative, double absolute) {
    inner_.relative_tolerance = relative;
    inner_.absolute_tolerance = absolute;
    inner_.max_panels = inner_max_panels;
  }

  double y_reach() const { return source_reach * std::sqrt(1 + s2_); }

  /// The outer breakpoints: the ends of the y-range (from 0 for an odd map), where mu_y
  /// crosses a piece end, and panels no wider than three sd of Y.
  std::vector<double> y_breakpoints() const {
    const double reach = y_reach(), from = odd_ ? 0.0 : -reach;
    std::vector<double> points{from, reach};
    for (std::size_t j = 1; j < pieces_.size(); ++j) points.push_back((1 + s2_) * pieces_[j].lower);
    split(from, reach, 3 * std::sqrt(1 + s2_), points);
    points = clipped(points, from, reach);
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    return points;
  }

  /// The inner integral over b at y, times the density of y: a Sample of D's integrand in y.
  Sample operator()(double y) const {
    const double mu_y = y / (1 + s2_);
    const std::pair<std::size_t, std::size_t> near = pieces_near(mu_y);
    const std::size_t first = near.first, last = near.second;  // lambdas capture no bindings
    std::vector<double> points;
    for (std::size_t j = first; j < last; ++j) add_b_breakpoints(pieces_[j], mu_y, points);
    thinned(points, min_gap_channel_sd * std::sqrt(sigma2_));
    std::vector<detail::PieceComponent> components;
    const double log_density_y = -0.5 * (y * y / (1 + s2_) + std::log(1 + s2_) + log_2pi);
    const double density_y = std::exp(log_density_y);
    if (!(density_y > 0)) return {0.0, 0.0};
    long evaluated = 0;
    auto h = [&](double b) -> Sample {
      components.clear();
      detail::add_piece_components(pieces_, lines_, first, last, {mu_y, v_y_, 1.0, sigma2_, b},
                                   components);
      evaluated += static_cast<long>(components.size());
      const detail::MixtureMoments mixture = detail::mixture_moments(components);
      return {std::exp(mixture.log_mass - 0.5 * log_2pi) * mixture.variance, 0.0};
    };
    AdaptiveOptions inner = inner_;
    inner.absolute_tolerance = inner_.absolute_tolerance / density_y;
    const AdaptiveResult r =
        over_budget() ? AdaptiveResult{} : integrate_adaptive(h, std::move(points), inner);
    work_.fetch_add(evaluated, std::memory_order_relaxed);
    return {density_y * r.value, density_y * r.error};
  }

  bool over_budget() const { return static_cast<double>(work_.load()) > max_work; }

 private:
  // The pieces [first, last) that meet mu_y +- piece_reach sd_y.
  std::pair<std::size_t, std::size_t> pieces_near(double mu_y) const {
    const double lower = mu_y - piece_reach * sd_y_, upper = mu_y + piece_reach * sd_y_;
    const auto first = std::upper_bound(pieces_.begin(), pieces_.end(), lower,
                                        [](double v, const AffinePiece& p) { return v < p.upper; });
    const auto last = std::lower_bound(first, pieces_.end(), upper,
                                       [](const AffinePiece& p, double v) { return p.lower < v; });
    return {static_cast<std::size_t>(first - pieces_.begin()),
            static_cast<std::size_t>(last - pieces_.begin())};
  }

  void add_b_breakpoints(const AffinePiece& piece, double mu_y, std::vector<double>& points) const {
    const double lower = std::max(piece.lower, mu_y - piece_reach * sd_y_);
    const double upper = std::min(piece.upper, mu_y + piece_reach * sd_y_);
    const double at_lower = piece.offset + piece.slope * lower;
    const double at_upper = piece.offset + piece.slope * upper;
    const double channel_sd = std::sqrt(sigma2_);
    const double from = std::min(at_lower, at_upper) - channel_reach * channel_sd;
    const double to = std::max(at_lower, at_upper) + channel_reach * channel_sd;
    points.push_back(from);
    points.push_back(to);
    points.push_back(piece.offset + piece.slope * std::clamp(mu_y, lower, upper));
    const double predictive = sigma2_ + piece.slope * piece.slope * v_y_;
    for (double end : {piece.lower, piece.upper})
      if (end >= lower && end <= upper)  // not clipped, not infinite: the posterior switches
        points.push_back(piece.offset + piece.slope * end);
    split(from, to, 6 * std::sqrt(predictive), points);
  }

  // Interior points splitting [from, to] into equal panels no wider than `width`.
  static void split(double from, double to, double width, std::vector<double>& points) {
    const double count = std::ceil((to - from) / width);
    for (double i = 1; i < count; ++i) points.push_back(from + (to - from) * i / count);
  }

  // Sorted, without points closer than `gap` to the one kept before (the last one kept): the
  // integrand is smooth on the channel's scale, and overlapping pieces pile up breakpoints.
  static void thinned(std::vector<double>& points, double gap) {
    std::sort(points.begin(), points.end());
    std::size_t kept = 0;
    for (std::size_t i = 1; i < points.size(); ++i)
      if (points[i] - points[kept] >= gap || i + 1 == points.size()) points[++kept] = points[i];
    points.resize(std::min(points.size(), kept + 1));
  }

  static std::vector<double> clipped(std::vector<double> points, double from, double to) {
    points.erase(std::remove_if(points.begin(), points.end(),
                                [&](double p) { return !(p >= from && p <= to); }),
                 points.end());
    return points;
  }

  const std::vector<AffinePiece>& pieces_;
  double s2_, sigma2_, v_y_, sd_y_;
  bool odd_;
  std::vector<detail::PieceLine> lines_;
  AdaptiveOptions inner_;
  mutable std::atomic<long> work_{0};
};

}  // namespace

SdrResult sdr_piecewise(const PiecewiseAffineEncoder& encoder, const Setting& setting,
                        const SdrOptions& options) {
  detail::validate(options);
  const double s2 = setting.si_noise_ratio(), sigma2 = 1.0 / setting.snr();
  constexpr double safety = 2.0;  // as sdr_modulo: aim below the request, report above
  const double target = options.relative_tolerance / safety;
  PiecewiseDistortion integrand(encoder, s2, sigma2);
  const std::vector<double> breakpoints = integrand.y_breakpoints();
  const double length = breakpoints.back() - breakpoints.front();
  AdaptiveOptions outer;
  outer.max_panels = options.max_panels;
  outer.parallel = options.parallel;
  // The SI alone reaches Var[X | Y] = v_y, so D <= v_y. A rough pass (a fixed rule on the first
  // panels, inner integrals to 1e-3 of that bound) finds the scale of D, which sets the absolute
  // tolerance of the inner integrals.
  double scale = s2 / (1 + s2);
  integrand.set_inner_tolerance(1e-3, 1e-3 * scale / length);
  const double rough = detail::integrate_fixed(integrand, breakpoints, options.parallel);
  if (rough > 0) scale = std::min(scale, rough);
  outer.relative_tolerance = 0.9 * target;
  AdaptiveResult r;
  for (int attempt = 0; attempt < 2; ++attempt) {
    integrand.set_inner_tolerance(0.3 * target, 0.3 * target * scale / length);
    r = integrate_adaptive(integrand, breakpoints, outer);
    if (r.converged || scale <= 4 * r.value) break;
    scale = r.value;
  }
  if (integrand.over_budget())
    throw outside_supported_range(
        "the SDR of this piecewise-affine encoder (" + std::to_string(encoder.pieces().size()) +
        " pieces) at P_Z/P_X = " + format_number(s2) + " and SNR = " + format_number(1 / sigma2) +
        " needs more than " + format_number(max_work) +
        " component evaluations: outside supported range");
  const double halves = integrand.odd() ? 2.0 : 1.0;
  r.value *= halves;
  r.error *= halves * safety;
  return detail::sdr_result(r, options.relative_tolerance);
}

}  // namespace modjscc::quadrature
