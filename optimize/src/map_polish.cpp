#include "map_polish.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <nlopt.hpp>

#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/quadrature/piecewise_sdr.hpp"
#include "modjscc/quadrature/power.hpp"

// The polish runs NLopt's LN_BOBYQA: the SDR is smooth in the pieces' parameters away from
// where two pieces meet but has no gradient at hand, and BOBYQA's quadratic models need few
// evaluations of it. Every point is evaluated by the exact engine at unit power (the power
// constraint is active: a larger map never does worse), the objective keeps its best point
// (NLopt's returned x is not always its best) and traps every exception (NLopt 2.7 would turn
// it into a bare "nlopt failure").

namespace modjscc::optimize::detail {

PiecewiseAffineEncoder unit_power(const PiecewiseAffineEncoder& encoder) {
  const double power = quadrature::encoder_power(encoder);
  if (!(power > 0)) throw outside_supported_range("a map of no power");
  PiecewiseAffineEncoder out = encoder.scaled(1 / std::sqrt(power));
  // Roundoff may leave E[A^2] a few ulps above 1: step down until it is not.
  for (double shrink = 1 - 4 * std::numeric_limits<double>::epsilon();
       quadrature::encoder_power(out) > 1; shrink *= shrink)
    out = encoder.scaled(shrink / std::sqrt(power));
  return out;
}

// Exact SDR of a map at unit power; 0 when the engine cannot integrate it.
double unit_power_sdr(const OddMap& map, const Setting& setting, double tolerance, bool parallel) {
  quadrature::SdrOptions options;
  options.relative_tolerance = tolerance;
  options.parallel = parallel;
  try {
    return quadrature::sdr_piecewise(unit_power(map.encoder()), setting, options).sdr;
  } catch (const outside_supported_range&) {
    return 0;
  } catch (const invalid_parameter&) {
    return 0;  // a polish step outside the encoder's ranges
  }
}

ExactMap best_exact(const std::vector<PiecewiseAffineEncoder>& maps, const Setting& setting,
                    double tolerance, bool parallel) {
  quadrature::SdrOptions options;
  options.relative_tolerance = tolerance;
  options.parallel = parallel;
  ExactMap best;
  for (std::size_t k = 0; k < maps.size(); ++k) {
    PiecewiseAffineEncoder unit = unit_power(maps[k]);
    const quadrature::SdrResult r = quadrature::sdr_piecewise(unit, setting, options);
    if (k == 0 || r.sdr > best.sdr.sdr) best = {std::move(unit), r, k};
  }
  return best;
}

namespace {

constexpr double max_width = 12, min_width = 1e-3, max_offset = 60, max_slope = 1e3;

// The polish's parameters: the central slope, then (width,) offset and slope of the innermost
// `count` pieces; the pieces beyond stay where they are.
class PolishObjective {
 public:
  PolishObjective(OddMap map, const PolishOptions& options, const Setting& setting)
      : base_(std::move(map)),
        count_(std::min(options.pieces, base_.pieces.size())),
        stride_(options.widths ? 3 : 2),
        setting_(setting),
        options_(options) {
    best_map_ = base_;
  }

  std::size_t count() const { return count_; }
  std::size_t stride() const { return stride_; }

  std::vector<double> parameters() const {
    std::vector<double> theta{base_.central_slope};
    double previous = 0;
    for (std::size_t i = 0; i < count_; ++i) {
      const OddPiece& p = base_.pieces[i];
      if (stride_ == 3) theta.push_back(p.start - previous);
      theta.insert(theta.end(), {p.offset, p.slope});
      previous = p.start;
    }
    return theta;
  }

  OddMap map_at(const double* theta) const {
    OddMap map = base_;
    map.central_slope = theta[0];
    double start = 0;
    for (std::size_t i = 0; i < count_; ++i) {
      const double* piece = theta + 1 + stride_ * i;
      start = stride_ == 3 ? start + piece[0] : base_.pieces[i].start;
      map.pieces[i] = {start, piece[stride_ - 2], piece[stride_ - 1]};
    }
    return map;
  }

  double operator()(const double* theta) {
    ++evaluations_;
    const OddMap map = map_at(theta);
    if (count_ < map.pieces.size() && map.pieces[count_ - 1].start >= map.pieces[count_].start)
      return 0;  // overtook a fixed piece
    const double sdr = unit_power_sdr(map, setting_, options_.tolerance, options_.parallel);
    if (sdr > best_sdr_) best_sdr_ = sdr, best_map_ = map;
    return sdr > 0 ? std::log(sdr) : -1e3;
  }

  long evaluations() const { return evaluations_; }
  const OddMap& best_map() const { return best_map_; }
  double best_sdr() const { return best_sdr_; }
  void seed(double sdr) { best_sdr_ = sdr; }

 private:
  OddMap base_;
  std::size_t count_, stride_;
  Setting setting_;
  const PolishOptions& options_;
  long evaluations_ = 0;
  OddMap best_map_;
  double best_sdr_ = 0;
};

}  // namespace

OddMap polish(const OddMap& map, const PolishOptions& options, const Setting& setting, double& sdr,
              long& evaluations) {
  PolishObjective objective(map, options, setting);
  const std::size_t count = objective.count(), stride = objective.stride();
  if (count == 0 || options.evaluations == 0) return map;  // one slope: the power fixes it
  objective.seed(sdr);
  std::vector<double> theta = objective.parameters();
  const std::size_t n = theta.size();
  std::vector<double> lower(n), upper(n), step(n);
  lower[0] = -max_slope, upper[0] = max_slope, step[0] = 0.05 * (std::abs(theta[0]) + 0.1);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t at = 1 + stride * i, offset = at + stride - 2, slope = at + stride - 1;
    if (stride == 3)
      lower[at] = min_width, upper[at] = max_width, step[at] = std::max(0.01, 0.05 * theta[at]);
    lower[offset] = -max_offset, upper[offset] = max_offset, step[offset] = 0.05;
    lower[slope] = -max_slope, upper[slope] = max_slope;
    step[slope] = 0.05 * (std::abs(theta[slope]) + 0.1);
  }
  for (std::size_t k = 0; k < n; ++k) {
    theta[k] = std::clamp(theta[k], lower[k], upper[k]);
    step[k] = std::min(step[k], 0.25 * (upper[k] - lower[k]));
  }
  nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(n));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_initial_step(step);
  opt.set_maxeval(options.evaluations);
  // Steps that gain less than the SDR's accuracy are noise; the budget bounds the rest.
  opt.set_ftol_abs(0.1 * options.tolerance);
  opt.set_xtol_rel(1e-6);
  struct Context {
    PolishObjective* objective;
    nlopt::opt* opt;
    std::exception_ptr error;
  } context{&objective, &opt, nullptr};
  opt.set_max_objective(
      [](unsigned, const double* x, double*, void* data) {
        auto* c = static_cast<Context*>(data);
        try {
          return (*c->objective)(x);
        } catch (...) {
          c->error = std::current_exception();
          c->opt->force_stop();
          return -1e3;
        }
      },
      &context);
  double value = 0;
  try {
    opt.optimize(theta, value);
  } catch (const std::exception&) {
    // roundoff_limited and other stops leave the best point in the objective
  }
  if (context.error) std::rethrow_exception(context.error);
  evaluations += objective.evaluations();
  sdr = objective.best_sdr();
  return objective.best_map();
}

}  // namespace modjscc::optimize::detail
