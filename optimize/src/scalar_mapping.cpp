#include "modjscc/optimize/scalar_mapping.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <nlopt.hpp>

#include "map_fit.hpp"
#include "mapping_iteration.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/quadrature/piecewise_sdr.hpp"
#include "modjscc/quadrature/power.hpp"

// How the ceiling is searched
// ---------------------------
// 1. The modulo optima (both representatives) by optimize_encoder: a start, and the floor.
// 2. Starts on the source grid: the linear map (relaxed from a lower SNR, where the optimum is
//    linear, up to the target), the better modulo optimum, and two sawtooths of other cell
//    widths; each is iterated to convergence at the target SNR and fitted by an odd map.
// 3. Each fitted map is evaluated by the exact engine at unit power; the best few are polished
//    by LN_BOBYQA over their innermost pieces (central slope, then width, offset and slope of
//    each piece), the SDR evaluated exactly at every point; the objective keeps its best point.
// 4. The best polished map, or the modulo optimum itself when nothing beats it, is reported
//    with its SDR at the final accuracy and its exact power.

namespace modjscc::optimize {
namespace {

constexpr double modulo_support = 10.5;  // the modulo map's pieces, as from_modulo's
constexpr double max_width = 12, min_width = 1e-3, max_offset = 60, max_slope = 1e3;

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
double unit_power_sdr(const detail::OddMap& map, const Setting& setting, double tolerance,
                      bool parallel) {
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

// The polish's parameters: the central slope, then width, offset and slope of the innermost
// `count` pieces; the pieces beyond stay where they are.
class PolishObjective {
 public:
  PolishObjective(detail::OddMap map, std::size_t count, const Setting& setting,
                  const ScalarMappingOptions& options)
      : base_(std::move(map)), count_(count), setting_(setting), options_(options) {
    best_map_ = base_;
  }

  std::vector<double> parameters() const {
    std::vector<double> theta{base_.central_slope};
    double previous = 0;
    for (std::size_t i = 0; i < count_; ++i) {
      const detail::OddPiece& p = base_.pieces[i];
      theta.insert(theta.end(), {p.start - previous, p.offset, p.slope});
      previous = p.start;
    }
    return theta;
  }

  detail::OddMap map_at(const double* theta) const {
    detail::OddMap map = base_;
    map.central_slope = theta[0];
    double start = 0;
    for (std::size_t i = 0; i < count_; ++i) {
      start += theta[1 + 3 * i];
      map.pieces[i] = {start, theta[2 + 3 * i], theta[3 + 3 * i]};
    }
    return map;
  }

  double operator()(const double* theta) {
    ++evaluations_;
    const detail::OddMap map = map_at(theta);
    if (count_ < map.pieces.size() && map.pieces[count_ - 1].start >= map.pieces[count_].start)
      return 0;  // overtook a fixed piece
    const double sdr = unit_power_sdr(map, setting_, options_.polish_tolerance, options_.parallel);
    if (sdr > best_sdr_) best_sdr_ = sdr, best_map_ = map;
    return sdr > 0 ? std::log(sdr) : -1e3;
  }

  long evaluations() const { return evaluations_; }
  const detail::OddMap& best_map() const { return best_map_; }
  double best_sdr() const { return best_sdr_; }
  void seed(double sdr) { best_sdr_ = sdr; }

 private:
  detail::OddMap base_;
  std::size_t count_;
  Setting setting_;
  const ScalarMappingOptions& options_;
  long evaluations_ = 0;
  detail::OddMap best_map_;
  double best_sdr_ = 0;
};

// Polishes `map` (exact SDR `sdr`); returns the best map seen and counts the evaluations.
detail::OddMap polish(const detail::OddMap& map, double& sdr, long& evaluations,
                      const Setting& setting, const ScalarMappingOptions& options) {
  const std::size_t count =
      std::min(map.pieces.size(), static_cast<std::size_t>(options.polished_pieces));
  if (count == 0) return map;  // one slope: the power fixes it
  PolishObjective objective(map, count, setting, options);
  objective.seed(sdr);
  std::vector<double> theta = objective.parameters();
  const std::size_t n = theta.size();
  std::vector<double> lower(n), upper(n), step(n);
  lower[0] = -max_slope, upper[0] = max_slope, step[0] = 0.05 * (std::abs(theta[0]) + 0.1);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t w = 1 + 3 * i;
    lower[w] = min_width, upper[w] = max_width;
    lower[w + 1] = -max_offset, upper[w + 1] = max_offset;
    lower[w + 2] = -max_slope, upper[w + 2] = max_slope;
    step[w] = std::max(0.01, 0.05 * theta[w]);
    step[w + 1] = 0.05;
    step[w + 2] = 0.05 * (std::abs(theta[w + 2]) + 0.1);
  }
  for (std::size_t k = 0; k < n; ++k) {
    theta[k] = std::clamp(theta[k], lower[k], upper[k]);
    step[k] = std::min(step[k], 0.25 * (upper[k] - lower[k]));
  }
  nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(n));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_initial_step(step);
  opt.set_maxeval(options.polish_evaluations);
  // Steps that gain less than the SDR's accuracy are noise; the budget bounds the rest.
  opt.set_ftol_abs(0.1 * options.polish_tolerance);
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

struct Candidate {
  MappingStart start;
  detail::OddMap map;
};

void validate(const ScalarMappingOptions& o) {
  require_closed_interval("max_pieces", o.max_pieces, 1,
                          static_cast<double>(PiecewiseAffineEncoder::max_pieces));
  require_closed_interval("grid_points", o.grid_points, 201, 20001);
  if (o.grid_points % 2 != 1)
    throw invalid_parameter("grid_points", o.grid_points, "odd numbers in [201, 20001]");
  require_closed_interval("relaxation_db", o.relaxation_db, 0, 60);
  require_closed_interval("polished_starts", o.polished_starts, 0, 8);
  require_closed_interval("polish_evaluations", o.polish_evaluations, 0, 100000);
  require_closed_interval("polished_pieces", o.polished_pieces, 0, 64);
  require_closed_interval("polish_tolerance", o.polish_tolerance, 1e-13, 1e-2);
  require_closed_interval("final_tolerance", o.final_tolerance, 1e-13, 1e-2);
}

}  // namespace

ScalarMappingResult best_scalar_mapping(const Setting& setting,
                                        const ScalarMappingOptions& options) {
  validate(options);
  const auto began = std::chrono::steady_clock::now();
  ScalarMappingResult result;
  EncoderSearchOptions modulo_options;
  modulo_options.parallel = options.parallel;
  result.modulo_lattice = optimize_encoder(setting, modulo_options);
  modulo_options.representative = Representative::centroid;
  result.modulo_centroid = optimize_encoder(setting, modulo_options);
  const EncoderSearchResult& modulo = result.modulo_lattice.sdr >= result.modulo_centroid.sdr
                                          ? result.modulo_lattice
                                          : result.modulo_centroid;
  const int half_pieces = (options.max_pieces - 1) / 2;

  detail::IterationOptions iteration;
  iteration.max_points = options.grid_points;
  const double s2 = setting.si_noise_ratio();
  const detail::GridMap grid = detail::source_grid(s2, iteration);
  // The starts, as maps on the grid.
  std::vector<std::pair<std::string, detail::GridMap>> starts;
  {
    detail::GridMap linear = grid;
    for (std::size_t i = 0; i < linear.values.size(); ++i) linear.values[i] = linear.x(i);
    starts.emplace_back("linear", linear);
    const ModuloEncoder best = modulo.encoder();
    starts.emplace_back("modulo", detail::sampled(PiecewiseAffineEncoder::from_modulo(best), grid));
    // Sawtooths about the optimum's cell width (or width 2 when the optimum is linear).
    const bool folded = best.delta() < 8 && std::abs(best.alpha() - best.beta()) > 1e-3;
    const double width = folded ? best.delta() : 2.0;
    for (double factor : {0.7, 1.4}) {
      const ModuloEncoder sawtooth(0.0, 1.0, factor * width);
      starts.emplace_back("sawtooth " + format_number(factor) + "x",
                          detail::sampled(PiecewiseAffineEncoder::from_modulo(sawtooth), grid));
    }
  }
  std::vector<Candidate> candidates;
  for (const auto& [name, map] : starts) {
    detail::IterationOptions o = iteration;
    o.relaxation_db = name == "linear" ? options.relaxation_db : 0.0;
    const detail::IterationResult iterated = detail::iterate_mapping(map, s2, setting.snr(), o);
    Candidate c;
    c.map = detail::fit_odd_map(iterated.map, half_pieces);
    c.start.name = name;
    c.start.iterations = iterated.iterations;
    c.start.pieces = static_cast<int>(2 * c.map.pieces.size() + 1);
    c.start.sdr_fitted = c.start.sdr =
        unit_power_sdr(c.map, setting, options.polish_tolerance, options.parallel);
    candidates.push_back(std::move(c));
  }
  // Polish the best fitted maps (ties by start order).
  std::vector<std::size_t> order(candidates.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return candidates[a].start.sdr_fitted > candidates[b].start.sdr_fitted;
  });
  for (std::size_t k = 0; k < order.size() && k < static_cast<std::size_t>(options.polished_starts);
       ++k) {
    Candidate& c = candidates[order[k]];
    if (!(c.start.sdr_fitted > 0) || options.polish_evaluations == 0) continue;
    c.map = polish(c.map, c.start.sdr, c.start.evaluations, setting, options);
    c.start.polished = true;
  }
  // The best start against the modulo optimum itself.
  const Candidate* best = nullptr;
  for (const Candidate& c : candidates) {
    result.starts.push_back(c.start);
    if (c.start.sdr > 0 && (best == nullptr || c.start.sdr > best->start.sdr)) best = &c;
  }
  quadrature::SdrOptions final_options;
  final_options.relative_tolerance = options.final_tolerance;
  final_options.parallel = options.parallel;
  const auto evaluate = [&](const PiecewiseAffineEncoder& encoder, const std::string& name) {
    const PiecewiseAffineEncoder unit = unit_power(encoder);
    const quadrature::SdrResult r = quadrature::sdr_piecewise(unit, setting, final_options);
    if (r.sdr > result.sdr) {
      result.encoder = unit;
      result.best_start = name;
      result.sdr = r.sdr;
      result.sdr_error_estimate = r.error_estimate;
    }
  };
  if (best != nullptr) evaluate(best->map.encoder(), best->start.name);
  const double support =
      std::min(modulo_support, modulo.delta * (half_pieces + 0.5) - 1e-9 * modulo.delta);
  evaluate(detail::odd_map_from_modulo(modulo.encoder(), support).encoder(), "modulo optimum");
  result.power = quadrature::encoder_power(result.encoder);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return result;
}

}  // namespace modjscc::optimize
