#pragma once
/// \file
/// The `ceiling` job: a locally optimal scalar encoder at one setting (best_scalar_mapping),
/// against the modulo optima and the two-sided bound.

#include "modjscc/api/report.hpp"
#include "modjscc/api/setting_request.hpp"
#include "modjscc/optimize/scalar_mapping.hpp"

namespace modjscc::api {

/// The ceiling's range: SNR in [-20, 40] dB and P_X/P_Z in [-30, 30] dB (the source grid
/// resolves the SI up to there). The `ceiling` job and ceiling rows of `table` check it.
constexpr double ceiling_min_snr_db = -20, ceiling_max_snr_db = 40, ceiling_max_ratio_db = 30;

struct CeilingRequest {
  SettingRequest setting;
  /// The most pieces of the fitted maps, in [1, 4095] (the modulo optimum, when it wins, keeps
  /// its cells).
  long pieces = optimize::ScalarMappingOptions{}.max_pieces;

  /// Throws invalid_parameter outside the search's range: SNR in [-20, 40] dB and P_X/P_Z in
  /// [-30, 30] dB (the source grid resolves the SI up to there), pieces in [1, 4095].
  void validate() const;
};

struct CeilingReport {
  Setting setting;
  optimize::ScalarMappingResult result;
};

/// Validates the request and searches (OpenMP inside unless `parallel` is false).
CeilingReport run_ceiling(const CeilingRequest& request, bool parallel = true);

/// snr_db, px, pz, sdr, sdr_db, power, sdr_modulo (the better representative), sdr_modulo_db,
/// gap_db (ceiling over modulo), sdr_two_sided, gap_to_bound_db, pieces, symmetry, min_slope,
/// max_slope, best_start, starts (name, sdr, sdr_fitted, pieces, polished, iterations,
/// evaluations), modulo_lattice and modulo_centroid (their optima), and the map: breakpoints,
/// offsets and slopes (f applied to X / sqrt(P_X)); full adds seconds.
Json to_json(const CeilingReport& report, Detail detail = Detail::standard);

}  // namespace modjscc::api
