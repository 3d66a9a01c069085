#pragma once
/// \file
/// The `optimize` job: the modulo encoder of highest SDR under E[A^2] <= 1 at one setting.

#include "modjscc/api/report.hpp"
#include "modjscc/api/setting_request.hpp"
#include "modjscc/optimize/encoder_search.hpp"

namespace modjscc::api {

struct OptimizeRequest {
  SettingRequest setting;
  Representative representative = Representative::lattice;

  /// The setting within the optimizer's range (require_optimizable).
  void validate() const { require_optimizable(setting); }
};

struct OptimizeReport {
  Setting setting;
  optimize::EncoderSearchResult result;
};

/// Validates the request and searches (in parallel inside each SDR evaluation unless
/// `parallel` is false). A failed search is reported in result.status, not thrown.
OptimizeReport run_optimize(const OptimizeRequest& request, bool parallel = true);

/// The optimum's own fields: representative, alpha, beta, delta, power, sdr, sdr_db.
Json optimum_json(const optimize::EncoderSearchResult& result);

/// snr_db, px, pz, the optimum's fields, sdr_linear, sdr_two_sided, evaluations, status; full
/// adds sdr_error_estimate, message and seconds.
Json to_json(const OptimizeReport& report, Detail detail = Detail::standard);

}  // namespace modjscc::api
