#include "modjscc/api/ceiling_job.hpp"

#include <algorithm>

#include "modjscc/api/optimize_job.hpp"
#include "modjscc/core/closed_forms.hpp"
#include "modjscc/core/invalid_parameter.hpp"

namespace modjscc::api {
void CeilingRequest::validate() const {
  setting.validate();
  const double snr_db = to_db(channel_snr(setting.snr_db, setting.snr));
  if (!(snr_db >= ceiling_min_snr_db - 1e-9 && snr_db <= ceiling_max_snr_db + 1e-9)) {
    if (setting.snr_db)
      throw invalid_parameter("snr_db", *setting.snr_db, "[-20, 40] for the ceiling");
    throw invalid_parameter("snr", *setting.snr, "[0.01, 1e4] for the ceiling");
  }
  const double ratio_db =
      to_db(setting.px / si_noise_power(setting.px, setting.pz, setting.si_correlation));
  if (!(std::abs(ratio_db) <= ceiling_max_ratio_db + 1e-9)) {
    if (setting.pz)
      throw invalid_parameter("pz", *setting.pz,
                              "[1e-3, 1e3] x " + parameter_name("px") + " = " +
                                  format_number(setting.px) +
                                  " (P_X/P_Z from -30 to 30 dB) for the ceiling");
    throw invalid_parameter("si_correlation", *setting.si_correlation,
                            "[0.0316, 0.9995] (P_X/P_Z from -30 to 30 dB) for the ceiling");
  }
  require_closed_interval("pieces", static_cast<double>(pieces), 1,
                          PiecewiseAffineEncoder::max_pieces - 1);
}

CeilingReport run_ceiling(const CeilingRequest& request, bool parallel) {
  request.validate();
  const Setting setting = request.setting.setting();
  optimize::ScalarMappingOptions options;
  options.max_pieces = static_cast<int>(request.pieces);
  options.parallel = parallel;
  CeilingReport report{setting, optimize::best_scalar_mapping(setting, options)};
  require_finite_report(to_json(report, Detail::full), "ceiling");
  return report;
}

Json to_json(const CeilingReport& report, Detail detail) {
  const Setting& s = report.setting;
  const optimize::ScalarMappingResult& r = report.result;
  const std::vector<AffinePiece>& pieces = r.encoder.pieces();
  Json breakpoints = Json::array(), offsets = Json::array(), slopes = Json::array();
  double min_slope = pieces.front().slope, max_slope = min_slope;
  for (const AffinePiece& p : pieces) {
    if (&p != &pieces.front()) breakpoints.push_back(p.lower);
    offsets.push_back(p.offset);
    slopes.push_back(p.slope);
    min_slope = std::min(min_slope, p.slope);
    max_slope = std::max(max_slope, p.slope);
  }
  Json starts = Json::array();
  for (const optimize::MappingStart& start : r.starts)
    starts.push_back({{"name", start.name},
                      {"sdr", start.sdr},
                      {"sdr_fitted", start.sdr_fitted},
                      {"pieces", start.pieces},
                      {"polished", start.polished},
                      {"iterations", start.iterations},
                      {"evaluations", start.evaluations}});
  const double two_sided = sdr_two_sided(s);
  Json out = {{"snr_db", to_db(s.snr())},
              {"px", s.px()},
              {"pz", s.pz()},
              {"sdr", r.sdr},
              {"sdr_db", to_db(r.sdr)},
              {"sdr_error_estimate", r.sdr_error_estimate},
              {"power", r.power},
              {"sdr_modulo", r.sdr_modulo()},
              {"sdr_modulo_db", to_db(r.sdr_modulo())},
              {"gap_db", to_db(r.sdr / r.sdr_modulo())},
              {"sdr_two_sided", two_sided},
              {"gap_to_bound_db", to_db(two_sided / r.sdr)},
              {"pieces", pieces.size()},
              {"symmetry", r.encoder.is_odd() ? "odd" : "none"},
              {"min_slope", min_slope},
              {"max_slope", max_slope},
              {"best_start", r.best_start},
              {"starts", starts},
              {"modulo_lattice", optimum_json(r.modulo_lattice)},
              {"modulo_centroid", optimum_json(r.modulo_centroid)},
              {"breakpoints", breakpoints},
              {"offsets", offsets},
              {"slopes", slopes}};
  if (detail == Detail::full) out["seconds"] = r.seconds;
  return out;
}

}  // namespace modjscc::api
