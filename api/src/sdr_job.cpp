#include "modjscc/api/sdr_job.hpp"

#include "modjscc/core/closed_forms.hpp"
#include "modjscc/core/invalid_parameter.hpp"
#include "modjscc/quadrature/power.hpp"

namespace modjscc::api {

void SdrRequest::validate() const {
  setting.validate();
  for (auto [value, name] : {std::pair{&alpha, "alpha"}, {&beta, "beta"}, {&delta, "delta"}})
    if (!*value) throw missing_parameter(parameter_name(name) + " is required");
  const ModuloEncoder encoder(*alpha, *beta, *delta, representative);
  if (normalize) normalized(encoder);
  require_closed_interval("relative_tolerance", relative_tolerance, 1e-13, 0.1);
}

SdrReport run_sdr(const SdrRequest& request) {
  request.validate();
  const Setting setting = request.setting.setting();
  ModuloEncoder encoder(*request.alpha, *request.beta, *request.delta, request.representative);
  if (request.normalize) encoder = normalized(encoder);
  quadrature::SdrOptions options;
  options.relative_tolerance = request.relative_tolerance;
  options.parallel = request.parallel;
  SdrReport report{setting, encoder, quadrature::encoder_power(encoder),
                   quadrature::sdr_modulo(encoder, setting, options)};
  require_finite_report(to_json(report, Detail::full), "sdr");
  return report;
}

Json to_json(const SdrReport& report, Detail detail) {
  const Setting& s = report.setting;
  const quadrature::SdrResult& r = report.result;
  Json out = {{"snr_db", to_db(s.snr())},
              {"px", s.px()},
              {"pz", s.pz()},
              {"representative", to_string(report.encoder.representative())},
              {"alpha", report.encoder.alpha()},
              {"beta", report.encoder.beta()},
              {"delta", report.encoder.delta()},
              {"power", report.power},
              {"admissible", report.power <= 1.0},
              {"sdr", r.sdr},
              {"sdr_db", to_db(r.sdr)},
              {"distortion", r.distortion * s.px()},
              {"error_estimate", r.error_estimate},
              {"sdr_linear", sdr_linear(s)},
              {"sdr_two_sided", sdr_two_sided(s)},
              {"sdr_no_si", sdr_no_si(s)}};
  if (detail == Detail::full) {
    out["relative_error_estimate"] = r.relative_error_estimate;
    out["evaluations"] = r.evaluations;
    out["panels"] = r.panels;
    out["status"] = quadrature::to_string(r.status);
  }
  return out;
}

}  // namespace modjscc::api
