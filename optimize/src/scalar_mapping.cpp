#include "modjscc/optimize/scalar_mapping.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "map_fit.hpp"
#include "map_polish.hpp"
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
//    over their innermost pieces (map_polish.hpp).
// 4. The best polished map, or the modulo optimum itself when nothing beats it, is reported
//    with its SDR at the final accuracy and its exact power.

namespace modjscc::optimize {
namespace {

constexpr double modulo_support = 10.5;  // the modulo map's pieces, as from_modulo's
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
        detail::unit_power_sdr(c.map, setting, options.polish_tolerance, options.parallel);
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
    c.map = detail::polish(c.map,
                           {static_cast<std::size_t>(options.polished_pieces), true,
                            options.polish_evaluations, options.polish_tolerance, options.parallel},
                           setting, c.start.sdr, c.start.evaluations);
    c.start.polished = true;
  }
  // The best start against the modulo optimum itself.
  const Candidate* best = nullptr;
  for (const Candidate& c : candidates) {
    result.starts.push_back(c.start);
    if (c.start.sdr > 0 && (best == nullptr || c.start.sdr > best->start.sdr)) best = &c;
  }
  // The modulo optimum keeps all its cells (Delta >= 0.1 in the ceiling's range: at most 211),
  // so that the answer is never below it whatever max_pieces is.
  std::vector<PiecewiseAffineEncoder> finalists;
  std::vector<std::string> names;
  if (best != nullptr) finalists.push_back(best->map.encoder()), names.push_back(best->start.name);
  finalists.push_back(detail::odd_map_from_modulo(modulo.encoder(), modulo_support).encoder());
  names.push_back("modulo optimum");
  const detail::ExactMap answer =
      detail::best_exact(finalists, setting, options.final_tolerance, options.parallel);
  result.encoder = answer.encoder;
  result.best_start = names[answer.index];
  result.sdr = answer.sdr.sdr;
  result.sdr_error_estimate = answer.sdr.error_estimate;
  result.power = quadrature::encoder_power(result.encoder);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return result;
}

}  // namespace modjscc::optimize
