#pragma once
/// \file
/// The `sdr` job: the SDR of given modulo coefficients with the exact MMSE decoder, next to the
/// closed-form references (linear scheme, two-sided bound, no SI).

#include <optional>

#include "modjscc/api/report.hpp"
#include "modjscc/api/setting_request.hpp"
#include "modjscc/quadrature/sdr.hpp"

namespace modjscc::api {

struct SdrRequest {
  SettingRequest setting;
  std::optional<double> alpha, beta, delta;  ///< required
  Representative representative = Representative::lattice;
  bool normalize = false;            ///< rescale (alpha, beta) to E[A^2] = 1 first
  double relative_tolerance = 1e-9;  ///< in [1e-13, 0.1] (below, roundoff limits the engine)
  bool parallel = true;              ///< OpenMP inside the SDR (the result does not depend on it)

  void validate() const;
};

struct SdrReport {
  Setting setting;
  ModuloEncoder encoder;  ///< as evaluated (after normalize)
  double power;           ///< E[A^2] of `encoder`
  quadrature::SdrResult result;
};

/// Validates and evaluates the request.
SdrReport run_sdr(const SdrRequest& request);

/// snr_db, px, pz, representative, alpha, beta, delta, power, admissible, sdr, sdr_db,
/// distortion (units of P_X), error_estimate, sdr_linear, sdr_two_sided, sdr_no_si; full adds
/// relative_error_estimate, evaluations, panels and status.
Json to_json(const SdrReport& report, Detail detail = Detail::standard);

}  // namespace modjscc::api
