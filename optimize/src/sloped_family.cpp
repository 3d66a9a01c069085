#include "modjscc/optimize/sloped_family.hpp"

#include <algorithm>
#include <chrono>

#include "map_fit.hpp"
#include "map_polish.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/quadrature/piecewise_sdr.hpp"
#include "modjscc/quadrature/power.hpp"

namespace modjscc::optimize {
namespace {

constexpr double modulo_support = 10.5;  // the modulo map's cells, as from_modulo's

}  // namespace

SlopedFamilyResult optimize_sloped(const Setting& setting, const SlopedFamilyOptions& options) {
  require_closed_interval("central_cells", options.central_cells, 1, 32);
  require_closed_interval("polish_evaluations", options.polish_evaluations, 0, 100000);
  require_closed_interval("polish_tolerance", options.polish_tolerance, 1e-13, 1e-2);
  require_closed_interval("final_tolerance", options.final_tolerance, 1e-13, 1e-2);
  const auto began = std::chrono::steady_clock::now();
  SlopedFamilyResult result;
  EncoderSearchOptions modulo_options;
  modulo_options.representative = options.representative;
  modulo_options.parallel = options.parallel;
  result.modulo = optimize_encoder(setting, modulo_options);
  result.delta = result.modulo.delta;
  const std::size_t most_cells = (PiecewiseAffineEncoder::max_pieces - 1) / 2;
  const double support =
      std::min(modulo_support, result.delta * (static_cast<double>(most_cells) + 0.5) * 0.999);
  const detail::OddMap modulo = detail::odd_map_from_modulo(result.modulo.encoder(), support);
  double sdr = detail::unit_power_sdr(modulo, setting, options.polish_tolerance, options.parallel);
  const detail::OddMap sloped =
      detail::polish(modulo,
                     {static_cast<std::size_t>(options.central_cells), false,
                      options.polish_evaluations, options.polish_tolerance, options.parallel},
                     setting, sdr, result.evaluations);
  // The search's best against the modulo optimum itself, both exactly.
  const detail::ExactMap best = detail::best_exact({sloped.encoder(), modulo.encoder()}, setting,
                                                   options.final_tolerance, options.parallel);
  result.encoder = best.encoder;
  result.sdr = best.sdr.sdr;
  result.sdr_error_estimate = best.sdr.error_estimate;
  result.power = quadrature::encoder_power(result.encoder);
  // Cells 0..central_cells of the unit-power map (its pieces are the cells, in order).
  const std::vector<AffinePiece>& pieces = result.encoder.pieces();
  const std::size_t middle = pieces.size() / 2;
  for (std::size_t k = 0;
       k <= static_cast<std::size_t>(options.central_cells) && middle + k < pieces.size(); ++k) {
    result.offsets.push_back(pieces[middle + k].offset);
    result.slopes.push_back(pieces[middle + k].slope);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return result;
}

}  // namespace modjscc::optimize
