#pragma once
// The last step of the ceiling and of the sloped family: an odd map's innermost pieces moved by
// NLopt on the exact engine, at unit power.

#include <cstddef>
#include <vector>

#include "modjscc/core/piecewise_affine.hpp"
#include "modjscc/core/setting.hpp"
#include "modjscc/quadrature/sdr.hpp"
#include "odd_map.hpp"

namespace modjscc::optimize::detail {

struct PolishOptions {
  std::size_t pieces = 4;   ///< the innermost pieces that move (besides the central slope)
  bool widths = true;       ///< their widths move too (else only offsets and slopes)
  int evaluations = 100;    ///< exact SDR evaluations at most
  double tolerance = 1e-6;  ///< of each SDR
  bool parallel = true;
};

/// `encoder` scaled to E[A^2] <= 1, as close to 1 as roundoff allows; outside_supported_range
/// for a map of no power.
PiecewiseAffineEncoder unit_power(const PiecewiseAffineEncoder& encoder);

/// The exact SDR of `map` at unit power, to `tolerance`; 0 when the engine cannot integrate it
/// or the map leaves the encoder's ranges.
double unit_power_sdr(const OddMap& map, const Setting& setting, double tolerance, bool parallel);

/// A map at unit power and its exact SDR.
struct ExactMap {
  PiecewiseAffineEncoder encoder{{}, {0.0}, {0.0}};
  quadrature::SdrResult sdr;
  std::size_t index = 0;  ///< its place among the maps it was chosen from
};

/// Of `maps` (not empty), the one of highest exact SDR at unit power, to `tolerance` (the first
/// of equals): how a search picks its answer among its candidates.
ExactMap best_exact(const std::vector<PiecewiseAffineEncoder>& maps, const Setting& setting,
                    double tolerance, bool parallel);

/// The best map the polish finds from `map`, whose SDR `sdr` is (to options.tolerance): `sdr`
/// becomes the best map's, and `evaluations` grows by those spent.
OddMap polish(const OddMap& map, const PolishOptions& options, const Setting& setting, double& sdr,
              long& evaluations);

}  // namespace modjscc::optimize::detail
